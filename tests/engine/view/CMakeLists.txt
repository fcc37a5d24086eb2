# Mirrors engine/view: the server and its protocol, the live and log sources.
haptic_add_test(NAME test_view SOURCES test_view_server.cpp test_log_source.cpp view_client.cpp LIBRARIES haptic::view PLUGINS ALL)

# The command line refuses what it cannot serve, with its message.
function(view_cli_message name args expect)
  add_test(NAME view_cli.${name}
    COMMAND ${CMAKE_COMMAND} -DHAPTIC=$<TARGET_FILE:haptic> "-DARGS=${args}" "-DEXPECT=${expect}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_message_check.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(view_cli.${name} PROPERTIES ENVIRONMENT "HAPTIC_PLUGIN_PATH=")
endfunction()
view_cli_message(fast "run scenes/flat_wall.json --fast --view 0" "--view runs in real time")
view_cli_message(port "run scenes/flat_wall.json --view 70000" "--view \"70000\": expected [HOST:]PORT with a port from 0 to 65535")
view_cli_message(host "run scenes/flat_wall.json --view nohost:8080" "view: \"nohost\" is not an IP address")
view_cli_message(devices "run scenes/two_hands.json --view 0" "--view shows one device")
view_cli_message(record "run scenes/flat_wall.json --view 0 --duration 5s --record out.csv" "--record with --view: a viewed simulated scene repeats")
view_cli_message(log "view no_such_log.csv" "no_such_log.csv: cannot read the log")
view_cli_message(not_a_log "view scenes/flat_wall.json" "flat_wall.json: line 1: no column \"time_s\"")

# The page in a real browser: Debian's chromium, headless, driven by
# playwright-core (from the same pinned npm install as three.js). Exit 77 =
# skipped: no chromium on this machine.
if(HAPTIC_VIEW_NODE_MODULES)
  find_program(HAPTIC_NODE node REQUIRED)
  add_test(NAME view_browser
    COMMAND ${HAPTIC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs
            --haptic $<TARGET_FILE:haptic> --scene ${PROJECT_SOURCE_DIR}/scenes/flat_wall.json
            --modules ${HAPTIC_VIEW_NODE_MODULES} --screenshot ${CMAKE_CURRENT_BINARY_DIR}/view_flat_wall.png
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(view_browser PROPERTIES SKIP_RETURN_CODE 77 LABELS browser TIMEOUT 150
                       ENVIRONMENT "HAPTIC_PLUGIN_PATH=")
endif()
