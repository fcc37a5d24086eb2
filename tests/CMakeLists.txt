# Tests are not unity-built (CMAKE_UNITY_BUILD, .ci/run's sanitizer tree):
# their files' helpers in anonymous namespaces and their using-directives
# would meet in one translation unit. They share a precompiled header instead.
set(CMAKE_UNITY_BUILD OFF)
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(haptic_test_main OBJECT support/catch_main.cpp)
target_link_libraries(haptic_test_main PUBLIC Catch2::Catch2)
add_library(haptic_test_support STATIC support/test_paths.cpp)
target_include_directories(haptic_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(haptic_test_support PUBLIC haptic::engine haptic_allocation_counter Catch2::Catch2)
target_compile_definitions(haptic_test_support PUBLIC
  HAPTIC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HAPTIC_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}"
  HAPTIC_TEST_PLUGIN_DIR="${HAPTIC_PLUGIN_OUTPUT_DIR}")

# Catch2 and the headers nearly every test includes, precompiled once for
# every test executable (cmake/PrecompiledHeaders.cmake).
haptic_precompiled_header(NAME haptic_test_pch HEADER ${CMAKE_CURRENT_SOURCE_DIR}/support/test_pch.hpp PIE
  LIBRARIES haptic_test_support Catch2::Catch2)
# The tests' own code (assertions, set-up) at -O1 in optimized builds: -O3
# made it most of a Release build's time, and what they run (the engine, the
# plugins) keeps its -O3. The precompiled header must agree.
set(HAPTIC_TEST_OPTIMIZATION $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
if(TARGET haptic_test_pch)
  target_compile_options(haptic_test_pch PRIVATE ${HAPTIC_TEST_OPTIMIZATION})
endif()

# haptic_add_test(NAME n SOURCES ... [LIBRARIES ...] [DEPENDS ...] [PLUGINS name... | ALL])
# One Catch2 binary per folder: per folder of tests/engine (which mirrors
# engine/src, engine/bench and engine/view) and per plugin under
# tests/plugins. Every TEST_CASE becomes a CTest test.
# PLUGINS: the plugin files the test loads at run time (by plugin name, or
# ALL for tests that run whole scenes), built before it; a test that loads
# none waits for none.
function(haptic_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBRARIES;DEPENDS;PLUGINS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES} $<TARGET_OBJECTS:haptic_test_main>)
  target_link_libraries(${T_NAME} PRIVATE haptic_test_support Catch2::Catch2 ${T_LIBRARIES})
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  target_compile_options(${T_NAME} PRIVATE ${HAPTIC_TEST_OPTIMIZATION})
  haptic_use_precompiled_header(TARGET ${T_NAME} FROM haptic_test_pch)
  if("ALL" IN_LIST T_PLUGINS)
    get_property(_plugins GLOBAL PROPERTY HAPTIC_PLUGIN_TARGETS)
  else()
    set(_plugins "")
    foreach(_name IN LISTS T_PLUGINS)
      get_property(_target GLOBAL PROPERTY HAPTIC_PLUGIN_TARGET_${_name})
      if(NOT _target)
        message(FATAL_ERROR "haptic_add_test(${T_NAME}): no plugin named \"${_name}\"")
      endif()
      list(APPEND _plugins ${_target})
    endforeach()
  endif()
  if(_plugins)
    add_dependencies(${T_NAME} ${_plugins})
  endif()
  if(T_DEPENDS)
    add_dependencies(${T_NAME} ${T_DEPENDS})
  endif()
  # The sanitizer tree leaves out the cases tagged [long]: each repeats one
  # simulation over many hands, scenes or presses, reaches no code the other
  # cases miss, and takes most of a minute at -O0 under ASan. Release runs them.
  # A spec of exclusions alone would also match the hidden cases ([.measure]
  # and the like, run by hand), so it excludes them too.
  set(_spec "")
  if(HAPTIC_SANITIZE)
    set(_spec TEST_SPEC "~[long]~[.]")
  endif()
  catch_discover_tests(${T_NAME} ${_spec} WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    PROPERTIES ENVIRONMENT "HAPTIC_PLUGIN_PATH=")
endfunction()

haptic_add_subdirectories()
