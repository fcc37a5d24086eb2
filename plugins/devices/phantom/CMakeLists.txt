# OpenHaptics is loaded at run time (Boost.DLL): nothing of the SDK is needed to build.
haptic_add_plugin(NAME phantom KIND device
  SOURCES phantom_plugin.cpp phantom_device.cpp hd_library.cpp hd_error_table.cpp hd_release.cpp
  LIBRARIES haptic_devices_common)
