# The docs cannot drift from the code. Label "docs": the sanitizer stage of
# CI leaves these out (they check text and commands, and the Release tree
# already did).
#   docs.figures   every exact figure of README.md and docs/*.md is rerun and compared (tools/figures.py)
#   docs.snippets  every scene and command snippet is validated or run briefly (tools/snippets.py)
#   docs.links     no page points outside the repository
find_program(HAPTIC_PYTHON3 python3 REQUIRED)
set(_haptic_docs_env HAPTIC=$<TARGET_FILE:haptic> HAPTIC_BUILD=${PROJECT_BINARY_DIR}
    HAPTIC_PYTHONPATH=${PROJECT_BINARY_DIR}/python HAPTIC_PLUGIN_PATH=)
add_test(NAME docs.figures
  COMMAND ${CMAKE_COMMAND} -E env ${_haptic_docs_env}
          ${HAPTIC_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/figures.py --check
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME docs.snippets
  COMMAND ${CMAKE_COMMAND} -E env ${_haptic_docs_env}
          ${HAPTIC_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/snippets.py --check
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME docs.links
  COMMAND ${HAPTIC_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/snippets.py --links
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.figures docs.snippets PROPERTIES LABELS docs TIMEOUT 600)
set_tests_properties(docs.links PROPERTIES LABELS docs TIMEOUT 60)
