# examples/embed builds against an installed tree and runs a scene.
# (Not under the sanitizers: the installed libraries would need the example
# to be instrumented too.)
if(NOT HAPTIC_SANITIZE)
  add_test(NAME examples.embed_against_installed_package
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${PROJECT_BINARY_DIR}/tests/embed_check
      -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_check.cmake)
  set_tests_properties(examples.embed_against_installed_package PROPERTIES
    TIMEOUT 300 ENVIRONMENT "HAPTIC_PLUGIN_PATH=")
endif()

# The GNU parallel recipe (docs/scaling.md); setup.sh installs `parallel`.
find_program(GNU_PARALLEL parallel)
if(GNU_PARALLEL)
  add_test(NAME examples.bench_shards_with_gnu_parallel
    COMMAND ${CMAKE_COMMAND} -DHAPTIC=$<TARGET_FILE:haptic> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${PROJECT_BINARY_DIR}/tests/parallel_shards -P ${CMAKE_CURRENT_SOURCE_DIR}/parallel_shards_check.cmake)
  set_tests_properties(examples.bench_shards_with_gnu_parallel PROPERTIES TIMEOUT 300 ENVIRONMENT "HAPTIC_PLUGIN_PATH=")
else()
  message(STATUS "GNU parallel not found: the sharding recipe's test is not built (setup.sh installs it)")
endif()

# The Slurm recipe (docs/scaling.md, "Slurm") on a one-node cluster that the
# script starts and stops itself; setup.sh installs slurm-wlm and munge. It
# skips (77) when the cluster cannot start, saying why. Label "cluster": the
# sanitizer stage leaves it out (a shell script and the daemons, no new code).
add_test(NAME examples.bench_array_on_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_check.sh $<TARGET_FILE:haptic> ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR}/tests/slurm_array)
set_tests_properties(examples.bench_array_on_slurm PROPERTIES LABELS cluster SKIP_RETURN_CODE 77 TIMEOUT 240
  ENVIRONMENT "HAPTIC_PLUGIN_PATH=;OPERATORS=2;ARRAY_SIZE=3")
