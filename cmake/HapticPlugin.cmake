# haptic_add_plugin(NAME <name> KIND <device|collision|stabilizer> SOURCES ... [LIBRARIES ...])
# Builds plugins/<...> as a loadable module libhaptic_<kind>_<name>.so in the
# plugin directory, plus an (on demand) static library
# haptic_<kind>_<name>_static for applications (and tests) that link the
# plugin in; it exports the plugin's source folder as an include directory.
function(haptic_add_plugin)
  cmake_parse_arguments(P "" "NAME;KIND" "SOURCES;LIBRARIES" ${ARGN})
  set(target haptic_${P_KIND}_${P_NAME})
  add_library(${target} MODULE ${P_SOURCES})
  target_link_libraries(${target} PRIVATE haptic::engine ${P_LIBRARIES})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY "${HAPTIC_PLUGIN_OUTPUT_DIR}"
    INSTALL_RPATH "$ORIGIN/../..")
  install(TARGETS ${target} LIBRARY DESTINATION ${HAPTIC_PLUGIN_SUBDIR})

  add_library(${target}_static STATIC EXCLUDE_FROM_ALL ${P_SOURCES})
  target_compile_definitions(${target}_static PRIVATE HAPTIC_STATIC_PLUGIN)
  target_link_libraries(${target}_static PUBLIC haptic::engine ${P_LIBRARIES})
  target_include_directories(${target}_static PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_property(GLOBAL APPEND PROPERTY HAPTIC_PLUGIN_TARGETS ${target})
endfunction()

# Adds every immediate subdirectory of the current source dir that has a
# CMakeLists.txt, so a new plugin or test folder needs no edit elsewhere.
macro(haptic_add_subdirectories)
  file(GLOB _haptic_children LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
       CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
  list(SORT _haptic_children)
  foreach(_child IN LISTS _haptic_children)
    if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${_child}" AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_child}/CMakeLists.txt")
      add_subdirectory(${_child})
    endif()
  endforeach()
endmacro()
