# Mirrors engine/src/core: the engine and its tick, the rig, safety, surface
# friction and the servo channel, with the fakes (fakes.hpp) that the drive
# tests share.
haptic_add_test(NAME test_engine_core
  SOURCES test_engine.cpp test_rig.cpp test_safety.cpp test_surface_friction.cpp test_servo_channel.cpp
          test_faults_on_simulated_device.cpp test_flat_wall_end_to_end.cpp
  PLUGINS ALL)
