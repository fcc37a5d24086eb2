haptic_add_test(NAME test_collision_bullet
  SOURCES test_primitives.cpp
  LIBRARIES haptic_collision_bullet_static)
