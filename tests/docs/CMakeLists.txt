# The docs cannot drift from the code: every exact figure of docs/*.md is
# rerun and compared (tools/figures.py). Label "docs": the sanitizer stage
# of CI leaves it out (it checks text, and the Release tree already did).
find_program(HAPTIC_PYTHON3 python3 REQUIRED)
add_test(NAME docs.figures
  COMMAND ${CMAKE_COMMAND} -E env HAPTIC=$<TARGET_FILE:haptic> HAPTIC_PLUGIN_PATH=
          ${HAPTIC_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/figures.py --check
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.figures PROPERTIES LABELS docs TIMEOUT 600)
