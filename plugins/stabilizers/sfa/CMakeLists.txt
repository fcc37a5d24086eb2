haptic_add_plugin(NAME sfa KIND stabilizer SOURCES sfa_plugin.cpp LIBRARIES haptic_stabilizers_common)
