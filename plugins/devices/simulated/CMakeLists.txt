haptic_add_plugin(NAME simulated KIND device SOURCES
  simulated_plugin.cpp
  simulated_device.cpp
  axis_dynamics.cpp
  thermal_limiter.cpp
  position_sensor.cpp
  operator_model.cpp
  operator_factory.cpp
  prescribed_motion.cpp
  hand_script.cpp
  hand_operator.cpp)
