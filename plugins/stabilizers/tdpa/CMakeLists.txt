haptic_add_plugin(NAME tdpa KIND stabilizer SOURCES tdpa_stabilizer.cpp tdpa_plugin.cpp
  LIBRARIES haptic_stabilizers_common)
