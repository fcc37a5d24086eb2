# Force Dimension's DHD is loaded at run time (Boost.DLL): nothing of the SDK is needed to build.
haptic_add_plugin(NAME forcedimension KIND device
  SOURCES forcedimension_plugin.cpp forcedimension_device.cpp dhd_library.cpp dhd_error_table.cpp
          dhd_release.cpp dhd_device_types.cpp
  LIBRARIES haptic_devices_common)
