#pragma once
// The device types dhdGetSystemType reports (DHD_DEVICE_*), by their header
// names: messages name the type, and a type the plugin does not know gets a
// warning at open (docs/forcedimension.md lists the same).
#include <span>

namespace haptic::plugins::forcedimension {

struct DhdDeviceType {
  int code;
  const char* name;  // "DHD_DEVICE_OMEGA3"
};

std::span<const DhdDeviceType> dhd_device_types();

// The header name of `code`, or null for a type not in the table.
const char* dhd_device_type_name(int code) noexcept;

}  // namespace haptic::plugins::forcedimension
