haptic_add_plugin(NAME simulated KIND device SOURCES
  simulated_plugin.cpp
  simulated_device.cpp
  thermal_limiter.cpp
  position_sensor.cpp
  operator_model.cpp
  operator_factory.cpp
  operator_population.cpp
  prescribed_motion.cpp
  hand_script.cpp
  hand_operator.cpp)
# The inner loop of every simulated run: worth -O3 whatever the build type.
target_compile_options(haptic_device_simulated_objects PRIVATE -O3)
