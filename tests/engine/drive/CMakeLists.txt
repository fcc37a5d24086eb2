# Mirrors engine/src/drive: the Simulator (haptic::run) in its modes, with
# fault injection, on fakes (../core/fakes.hpp) and on the simulated device.
haptic_add_test(NAME test_engine_drive SOURCES test_servo_loop.cpp test_injected_device_faults.cpp PLUGINS ALL)
target_include_directories(test_engine_drive PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine/core)
