haptic_add_plugin(NAME none KIND stabilizer SOURCES none_stabilizer.cpp none_plugin.cpp
  LIBRARIES haptic_stabilizers_common)
