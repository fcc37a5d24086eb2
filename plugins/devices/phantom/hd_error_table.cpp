#include "hd_error_table.hpp"

#include <array>
#include <cstdio>

namespace haptic::plugins::phantom {
namespace {

constexpr std::array kTable{
    HdErrorEntry{hd::HD_INVALID_ENUM, "HD_INVALID_ENUM",
                 "the HD library did not accept a parameter name: the installed OpenHaptics is "
                 "older or newer than this plugin expects (a plugin bug otherwise)"},
    HdErrorEntry{hd::HD_INVALID_VALUE, "HD_INVALID_VALUE",
                 "a value was refused by the device (for a scheduler rate: the device does not "
                 "run at that rate; use 1000 Hz)"},
    HdErrorEntry{hd::HD_INVALID_OPERATION, "HD_INVALID_OPERATION",
                 "the call is not allowed in the device's current state (for example before "
                 "the scheduler started)"},
    HdErrorEntry{hd::HD_INVALID_INPUT_TYPE, "HD_INVALID_INPUT_TYPE",
                 "a parameter was read or written with the wrong type"},
    HdErrorEntry{hd::HD_BAD_HANDLE, "HD_BAD_HANDLE",
                 "the device handle is not valid (the device was closed or never opened)"},
    HdErrorEntry{hd::HD_WARM_MOTORS, "HD_WARM_MOTORS",
                 "the motors are too warm: the device limited its forces to protect them; let "
                 "it cool for a few minutes and lower the scene's stiffness or forces"},
    HdErrorEntry{hd::HD_EXCEEDED_MAX_FORCE, "HD_EXCEEDED_MAX_FORCE",
                 "a commanded force exceeded the device's nominal maximum force, so the device "
                 "switched its forces off; lower the scene's forces or the device's max_force"},
    HdErrorEntry{hd::HD_EXCEEDED_MAX_FORCE_IMPULSE, "HD_EXCEEDED_MAX_FORCE_IMPULSE",
                 "the force changed faster than the device allows (force impulse limit); use a "
                 "softer material, a stabilizer, or a lower force rate limit"},
    HdErrorEntry{hd::HD_EXCEEDED_MAX_VELOCITY, "HD_EXCEEDED_MAX_VELOCITY",
                 "the arm moved faster than the device's safe velocity, so forces were switched "
                 "off (often a sign of an unstable rendering: add damping or a stabilizer)"},
    HdErrorEntry{hd::HD_FORCE_ERROR, "HD_FORCE_ERROR",
                 "the device could not output the commanded force (amplifier or force error)"},
    HdErrorEntry{hd::HD_DEVICE_FAULT, "HD_DEVICE_FAULT",
                 "the device could not be opened or reported a fault: check that it is "
                 "connected and powered, that the driver is installed, and that the device "
                 "name matches one configured with the vendor's configuration tool "
                 "(PHANToM Configuration / Touch_Setup)"},
    HdErrorEntry{hd::HD_DEVICE_ALREADY_INITIATED, "HD_DEVICE_ALREADY_INITIATED",
                 "the device is already open, in this process or another program: close the "
                 "other program (a test utility, another haptic run) and try again"},
    HdErrorEntry{hd::HD_COMM_ERROR, "HD_COMM_ERROR",
                 "communication with the device was lost (cable, FireWire/Ethernet/USB link or "
                 "power); forces were switched off. Check the connection and restart"},
    HdErrorEntry{hd::HD_COMM_CONFIG_ERROR, "HD_COMM_CONFIG_ERROR",
                 "the communication link is misconfigured (port or driver settings): run the "
                 "vendor's configuration tool and check the interface settings"},
    HdErrorEntry{hd::HD_TIMER_ERROR, "HD_TIMER_ERROR",
                 "the servo timer could not run at the requested rate (unsupported rate or an "
                 "overloaded machine); use 1000 Hz"},
    HdErrorEntry{hd::HD_ILLEGAL_BEGIN, "HD_ILLEGAL_BEGIN",
                 "a haptic frame was begun where it is not allowed (plugin bug)"},
    HdErrorEntry{hd::HD_ILLEGAL_END, "HD_ILLEGAL_END",
                 "a haptic frame was ended without being begun (plugin bug)"},
    HdErrorEntry{hd::HD_FRAME_ERROR, "HD_FRAME_ERROR",
                 "a haptic frame could not complete (the servo tick took too long or state was "
                 "used outside a frame)"},
    HdErrorEntry{hd::HD_INVALID_PRIORITY, "HD_INVALID_PRIORITY",
                 "a scheduler callback priority was out of range (plugin bug)"},
    HdErrorEntry{hd::HD_SCHEDULER_FULL, "HD_SCHEDULER_FULL",
                 "the HD scheduler has no room for another callback: another part of the "
                 "program scheduled too many"},
    HdErrorEntry{hd::HD_INVALID_LICENSE, "HD_INVALID_LICENSE",
                 "OpenHaptics has no valid license on this machine: install or renew the "
                 "OpenHaptics license"},
};

}  // namespace

std::span<const HdErrorEntry> hd_error_table() { return kTable; }

const HdErrorEntry* find_hd_error(hd::HDerror code) noexcept {
  for (const auto& e : kTable)
    if (e.code == code) return &e;
  return nullptr;
}

std::string describe_hd_error(hd::HDerror code, int internal_code, const char* vendor_text) {
  char head[96];
  const HdErrorEntry* entry = find_hd_error(code);
  std::snprintf(head, sizeof head, "%s (0x%X, internal %d): ",
                entry ? entry->name : "unknown HD error", code, internal_code);
  std::string text = head;
  text += entry ? entry->meaning : "an error code this plugin does not know";
  if (vendor_text && *vendor_text) {
    text += " [HD: ";
    text += vendor_text;
    text += "]";
  }
  return text;
}

}  // namespace haptic::plugins::phantom
