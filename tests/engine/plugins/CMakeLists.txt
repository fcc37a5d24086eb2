# Mirrors engine/src/plugins: the registry, and the fixture plugin files it
# must refuse or load.
# Plugin files the registry must refuse, each in its own folder so that a
# scan of one folder meets exactly one kind of problem.
set(bad_dir "${PROJECT_BINARY_DIR}/tests/bad_plugins")
function(registry_fixture name source folder)
  add_library(${name} MODULE fixtures/${source})
  target_link_libraries(${name} PRIVATE haptic::engine)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${bad_dir}/${folder}" PREFIX "lib")
endfunction()
registry_fixture(haptic_test_wrong_abi wrong_abi_plugin.cpp wrong_abi)
registry_fixture(haptic_test_no_descriptor no_descriptor_plugin.cpp no_descriptor)
registry_fixture(haptic_test_duplicate_a duplicate_plugin.cpp duplicate)
registry_fixture(haptic_test_duplicate_b duplicate_plugin.cpp duplicate)
registry_fixture(haptic_test_good good_plugin.cpp good)

haptic_add_test(NAME test_engine_plugins SOURCES test_registry.cpp
  LIBRARIES haptic_stabilizer_none_static
  DEPENDS haptic_test_wrong_abi haptic_test_no_descriptor haptic_test_duplicate_a
          haptic_test_duplicate_b haptic_test_good)
target_compile_definitions(test_engine_plugins PRIVATE HAPTIC_TEST_BAD_PLUGIN_DIR="${bad_dir}")
