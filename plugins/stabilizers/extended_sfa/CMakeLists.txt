haptic_add_plugin(NAME extended_sfa KIND stabilizer SOURCES extended_sfa_plugin.cpp
  LIBRARIES haptic_stabilizers_common)
