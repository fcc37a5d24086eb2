haptic_add_test(NAME test_safety SOURCES test_safety.cpp)
