# Mirrors engine/bench: metrics/, verdicts/, runner/, report/, perf/, study/.
haptic_add_test(NAME test_bench
  SOURCES metrics/test_metrics.cpp metrics/test_felt_vibration.cpp metrics/test_first_touch.cpp metrics/test_early_verdict.cpp
          verdicts/test_stability.cpp verdicts/test_verdict_validation.cpp verdicts/test_claims.cpp
          runner/test_runner.cpp runner/test_population.cpp runner/test_zwidth.cpp runner/test_stability_map.cpp
          runner/test_claim_search.cpp runner/test_favourable_scenes.cpp
          runner/test_in_order.cpp runner/test_cell_statistics.cpp
          report/test_paper_report.cpp report/test_decimate.cpp report/test_slice_merge.cpp
          report/test_run_spool.cpp report/test_report_table.cpp
          perf/test_soak.cpp perf/test_perf_compare.cpp
          study/test_observer.cpp study/test_study_statistics.cpp
  LIBRARIES haptic::bench
  PLUGINS ALL)
target_include_directories(test_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The studies' runner (study/): the tasks simulated per virtual participant.
haptic_add_test(NAME test_study_runner
  SOURCES study/test_contact_study.cpp study/test_ranking_study.cpp
  LIBRARIES haptic::bench
  PLUGINS ALL)

# The reproduction report in headless Chromium (label "browser": the sanitizer stage leaves it out).
if(HAPTIC_VIEW_NODE_MODULES)
  find_program(HAPTIC_NODE node REQUIRED)
  add_test(NAME report_browser
    COMMAND ${HAPTIC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report/report_browser_test.mjs
            --haptic $<TARGET_FILE:haptic> --scene ${PROJECT_SOURCE_DIR}/tests/fixtures/scenes/claims/search.json
            --modules ${HAPTIC_VIEW_NODE_MODULES} --out ${CMAKE_CURRENT_BINARY_DIR}/report
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77 LABELS browser TIMEOUT 180
                       ENVIRONMENT "HAPTIC_PLUGIN_PATH=")
endif()
