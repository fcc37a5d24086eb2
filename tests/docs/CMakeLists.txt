# The docs cannot drift from the code: for each page (README.md, docs/*.md)
#   docs.figures.PAGE   its exact figures are rerun and compared (tools/figures.py)
#   docs.snippets.PAGE  its scene and command snippets are validated or run briefly (tools/snippets.py)
# and docs.links: no page points outside the repository. One test a page, so
# that CTest spreads the pages over its jobs. Label "docs": the sanitizer
# stage of CI leaves these out (they check text and commands, and the
# Release tree already did).
find_program(HAPTIC_PYTHON3 python3 REQUIRED)
set(_haptic_docs_env HAPTIC=$<TARGET_FILE:haptic> HAPTIC_BUILD=${PROJECT_BINARY_DIR}
    HAPTIC_PYTHONPATH=${PROJECT_BINARY_DIR}/python HAPTIC_PLUGIN_PATH=)
file(GLOB _haptic_doc_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
list(PREPEND _haptic_doc_pages ${PROJECT_SOURCE_DIR}/README.md)
set(_haptic_doc_tests docs.links)
foreach(_page IN LISTS _haptic_doc_pages)
  get_filename_component(_name "${_page}" NAME_WE)
  file(READ "${_page}" _text)
  # figures.py for a page with figures, snippets.py for one with blocks.
  foreach(_check IN ITEMS "figures;<!-- figure " "snippets;```|\n\n    ")
    list(GET _check 0 _tool)
    list(GET _check 1 _pattern)
    if(_text MATCHES "${_pattern}")
      add_test(NAME docs.${_tool}.${_name}
        COMMAND ${CMAKE_COMMAND} -E env ${_haptic_docs_env}
                ${HAPTIC_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/${_tool}.py --check ${_page}
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      list(APPEND _haptic_doc_tests docs.${_tool}.${_name})
    endif()
  endforeach()
endforeach()
add_test(NAME docs.links
  COMMAND ${HAPTIC_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/snippets.py --links
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(${_haptic_doc_tests} PROPERTIES LABELS docs TIMEOUT 600)
