haptic_add_plugin(NAME virtual_coupling KIND stabilizer
  SOURCES coupled_tool.cpp virtual_coupling_stabilizer.cpp virtual_coupling_plugin.cpp
  LIBRARIES haptic_stabilizers_common)
