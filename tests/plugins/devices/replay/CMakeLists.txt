haptic_add_test(NAME test_device_replay
  SOURCES test_replay_log.cpp test_replay_device.cpp test_replay_engine.cpp
  LIBRARIES haptic_device_replay_static
  PLUGINS replay simulated bullet none damping)
