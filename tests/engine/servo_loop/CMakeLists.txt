haptic_add_test(NAME test_servo_loop SOURCES test_servo_loop.cpp)
target_include_directories(test_servo_loop PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine/engine)
haptic_add_test(NAME test_servo_channel SOURCES test_servo_channel.cpp)
target_include_directories(test_servo_channel PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine/engine)
