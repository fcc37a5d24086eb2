# Mirrors engine/src/schema: units and the key tables (config).
haptic_add_test(NAME test_engine_schema SOURCES test_units.cpp test_config.cpp)
