#include "dhd_error_table.hpp"

#include <array>

#include "dhd_api.hpp"

namespace haptic::plugins::forcedimension {
namespace {

using namespace dhd;

constexpr std::array kTable{
    DhdErrorEntry{DHD_NO_ERROR, "DHD_NO_ERROR", "no error (the SDK reported a failure without a code)"},
    DhdErrorEntry{DHD_ERROR, "DHD_ERROR", "an unspecified error in the SDK or the device"},
    DhdErrorEntry{DHD_ERROR_COM, "DHD_ERROR_COM",
                  "communication with the device failed (USB cable, hub, power or the device "
                  "was switched off); forces are off. Check the connection and restart"},
    DhdErrorEntry{DHD_ERROR_DHC_BUSY, "DHD_ERROR_DHC_BUSY",
                  "the device controller is busy (another command is still running); try again"},
    DhdErrorEntry{DHD_ERROR_NO_DRIVER_FOUND, "DHD_ERROR_NO_DRIVER_FOUND",
                  "the SDK found no driver for the device: on Linux check that the user may "
                  "access the USB device (run as root or add a udev rule) and that the SDK "
                  "matches the device"},
    DhdErrorEntry{DHD_ERROR_NO_DEVICE_FOUND, "DHD_ERROR_NO_DEVICE_FOUND",
                  "no Force Dimension device was found: check that it is connected, powered "
                  "and not opened by another program, and the device_index / serial"},
    DhdErrorEntry{DHD_ERROR_NOT_AVAILABLE, "DHD_ERROR_NOT_AVAILABLE",
                  "the function is not available on this device or SDK version"},
    DhdErrorEntry{DHD_ERROR_TIMEOUT, "DHD_ERROR_TIMEOUT",
                  "the device did not answer in time (USB link overloaded or lost)"},
    DhdErrorEntry{DHD_ERROR_GEOMETRY, "DHD_ERROR_GEOMETRY",
                  "the SDK could not compute the device's kinematics (a position outside the "
                  "device's geometric model; the device may need a reset / calibration)"},
    DhdErrorEntry{DHD_ERROR_EXPERT_MODE_DISABLED, "DHD_ERROR_EXPERT_MODE_DISABLED",
                  "the call is in the SDK's expert section and expert mode was off (the plugin "
                  "turns expert mode on around its one expert call, dhdSetWatchdog: another "
                  "thread of this program turning it off in between would do this); set "
                  "device.watchdog = 0 to skip the call, and report it with the SDK release"},
    DhdErrorEntry{DHD_ERROR_NOT_IMPLEMENTED, "DHD_ERROR_NOT_IMPLEMENTED",
                  "this device or this SDK release does not offer the function the plugin called"},
    DhdErrorEntry{DHD_ERROR_OUT_OF_MEMORY, "DHD_ERROR_OUT_OF_MEMORY", "the SDK ran out of memory"},
    DhdErrorEntry{DHD_ERROR_DEVICE_NOT_READY, "DHD_ERROR_DEVICE_NOT_READY",
                  "the device is not ready (not calibrated / initialized, or still starting): "
                  "calibrate it as its manual says and try again"},
    DhdErrorEntry{DHD_ERROR_FILE_NOT_FOUND, "DHD_ERROR_FILE_NOT_FOUND",
                  "a file the SDK needs (a configuration file) was not found"},
    DhdErrorEntry{DHD_ERROR_CONFIGURATION, "DHD_ERROR_CONFIGURATION",
                  "the device's configuration could not be read or is invalid"},
    DhdErrorEntry{DHD_ERROR_INVALID_INDEX, "DHD_ERROR_INVALID_INDEX",
                  "the device index or ID does not name an open device (check device_index)"},
    DhdErrorEntry{DHD_ERROR_DEPRECATED, "DHD_ERROR_DEPRECATED",
                  "the function is deprecated in this SDK version"},
    DhdErrorEntry{DHD_ERROR_NULL_ARGUMENT, "DHD_ERROR_NULL_ARGUMENT",
                  "a null pointer was passed to the SDK (a plugin bug)"},
    DhdErrorEntry{DHD_ERROR_REDUNDANT_FAIL, "DHD_ERROR_REDUNDANT_FAIL",
                  "the device's redundant encoder check failed: the device switched its forces "
                  "off for safety; have the device checked"},
    DhdErrorEntry{DHD_ERROR_NOT_ENABLED, "DHD_ERROR_NOT_ENABLED",
                  "the feature is not enabled on this device"},
    DhdErrorEntry{DHD_ERROR_DEVICE_IN_USE, "DHD_ERROR_DEVICE_IN_USE",
                  "the device is already open in another program (or another run): close it"},
    DhdErrorEntry{DHD_ERROR_INVALID, "DHD_ERROR_INVALID", "an argument was invalid"},
    DhdErrorEntry{DHD_ERROR_NO_REGULATION, "DHD_ERROR_NO_REGULATION",
                  "the SDK reports that no regulation is running for the device (SDK 3.10.0 and "
                  "later; the vendor's meaning is not confirmed, the SDK's own words follow): "
                  "power-cycle the device and run again"},
};

}  // namespace

std::span<const DhdErrorEntry> dhd_error_table() { return kTable; }

const DhdErrorEntry* find_dhd_error(int code) noexcept {
  for (const auto& e : kTable)
    if (e.code == code) return &e;
  return nullptr;
}

std::string describe_dhd_error(int code, const char* vendor_text) {
  const DhdErrorEntry* entry = find_dhd_error(code);
  std::string text = entry ? entry->name : "unknown DHD error";
  text += " (" + std::to_string(code) + "): ";
  text += entry ? entry->meaning : "an error code this plugin does not know";
  if (vendor_text && *vendor_text) {
    text += " [DHD: ";
    text += vendor_text;
    text += "]";
  }
  return text;
}

std::string describe_force_off_cause(int cause) {
  switch (cause) {
    case DHD_FORCEOFF_NONE: return "DHD_FORCEOFF_NONE (no cause reported)";
    case DHD_FORCEOFF_BUTTON: return "DHD_FORCEOFF_BUTTON (the force button on the device was pressed)";
    case DHD_FORCEOFF_VELOCITY:
      return "DHD_FORCEOFF_VELOCITY (the handle moved faster than the device's safety velocity "
             "threshold; often a sign of unstable rendering: add damping or a stabilizer)";
    case DHD_FORCEOFF_WATCHDOG:
      return "DHD_FORCEOFF_WATCHDOG (the watchdog expired: no new force reached the device "
             "within the watchdog duration; the servo loop stalled or the machine is "
             "overloaded)";
    case DHD_FORCEOFF_SOFTWARE: return "DHD_FORCEOFF_SOFTWARE (forces were switched off by software)";
    case DHD_FORCEOFF_USBDISCN: return "DHD_FORCEOFF_USBDISCN (the USB connection was lost)";
    case DHD_FORCEOFF_DEADMAN: return "DHD_FORCEOFF_DEADMAN (the dead-man switch was released)";
    default: return "unknown force-off cause " + std::to_string(cause);
  }
}

}  // namespace haptic::plugins::forcedimension
