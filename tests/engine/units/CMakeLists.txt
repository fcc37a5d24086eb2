haptic_add_test(NAME test_units SOURCES test_units.cpp test_config.cpp)
