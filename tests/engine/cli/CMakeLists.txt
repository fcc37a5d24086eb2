# The command line as a researcher meets it, driven through the `haptic`
# binary: units on the command line, outputs checked before the work,
# "did you mean", what `validate` shows and warns about, labels, the bench
# report's units, plots. One CTest test per file, labelled "cli":
#   ctest --test-dir build -L cli --output-on-failure
# HAPTIC_CLI=path/to/another/haptic runs them against another build.
# The interpreter the Python module is built for when there is one (Debian's, with pytest), else python3.
if(Python3_EXECUTABLE)
  set(HAPTIC_CLI_PYTHON3 ${Python3_EXECUTABLE})
else()
  find_program(HAPTIC_CLI_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(HAPTIC_CLI_PYTHON3 python3)
endif()
if(HAPTIC_CLI_PYTHON3)
  execute_process(COMMAND ${HAPTIC_CLI_PYTHON3} -c "import pytest" RESULT_VARIABLE _haptic_cli_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT HAPTIC_CLI_PYTHON3 OR _haptic_cli_no_pytest)
  message(STATUS "haptic: command-line tests not registered: no python3 with pytest (Debian: python3-pytest)")
  return()
endif()
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_test IN LISTS _tests)
  get_filename_component(_name "${_test}" NAME_WE)
  string(REGEX REPLACE "^test_" "" _name "${_name}")
  add_test(NAME cli.${_name}
    COMMAND ${HAPTIC_CLI_PYTHON3} -m pytest -q -p no:cacheprovider "${_test}"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(cli.${_name} PROPERTIES LABELS cli TIMEOUT 300
    ENVIRONMENT "HAPTIC_CLI=$<TARGET_FILE:haptic>;HAPTIC_PLUGIN_PATH=;PYTHONDONTWRITEBYTECODE=1")
endforeach()
