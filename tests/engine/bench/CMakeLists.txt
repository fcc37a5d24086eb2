# Mirrors engine/bench: metrics/, verdicts/, runner/, perf/.
haptic_add_test(NAME test_bench
  SOURCES metrics/test_metrics.cpp metrics/test_felt_vibration.cpp
          verdicts/test_stability.cpp verdicts/test_verdict_validation.cpp
          runner/test_runner.cpp runner/test_population.cpp runner/test_zwidth.cpp runner/test_stability_map.cpp
          perf/test_soak.cpp
  LIBRARIES haptic::bench
  PLUGINS ALL)
target_include_directories(test_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
