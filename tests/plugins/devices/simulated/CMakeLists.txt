haptic_add_test(NAME test_device_simulated
  SOURCES test_axis_dynamics.cpp test_simulated_device.cpp test_operators.cpp
          test_stability_oracles.cpp test_engine_integration.cpp test_operator_population.cpp
  LIBRARIES haptic_device_simulated_static haptic::bench
  PLUGINS ALL)
