haptic_add_plugin(NAME damping KIND stabilizer SOURCES damping_stabilizer.cpp damping_plugin.cpp
  LIBRARIES haptic_stabilizers_common)
