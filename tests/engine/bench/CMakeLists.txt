# Mirrors engine/bench: metrics/, verdicts/, runner/, perf/.
haptic_add_test(NAME test_bench_metrics
  SOURCES metrics/test_metrics.cpp metrics/test_felt_vibration.cpp metrics/test_first_touch.cpp
          verdicts/test_stability.cpp verdicts/test_claims.cpp
  LIBRARIES haptic::bench)
haptic_add_test(NAME test_bench_runner
  SOURCES runner/test_runner.cpp runner/test_population.cpp runner/test_zwidth.cpp runner/test_stability_map.cpp
          verdicts/test_verdict_validation.cpp perf/test_soak.cpp
  LIBRARIES haptic::bench
  PLUGINS ALL)
target_include_directories(test_bench_runner PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(test_bench_metrics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
