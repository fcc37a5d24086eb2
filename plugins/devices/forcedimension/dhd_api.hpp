#pragma once
// The subset of Force Dimension's DHD API (dhdc.h) the plugin uses,
// re-declared so that nothing of the SDK is needed to build. Names, values
// and signatures as the vendor's headers (3.5.1 to 3.17.5) declare them;
// docs/forcedimension.md lists the sources and what differs per release
// (dhd_release.hpp). The functions have C linkage; the trailing `char ID`
// selects a device (-1 = the default device, the last one opened).
//
// Return convention: 0 on success, -1 on error (then dhdErrorGetLast(), per
// calling thread, says which); some calls also return positive non-errors
// (DHD_TIMEGUARD, DHD_MOTOR_SATURATED). Units: m, m/s, N.
namespace haptic::plugins::forcedimension::dhd {

// Error codes (enum dhd_errors in dhdc.h, values in declaration order).
enum Error : int {
  DHD_NO_ERROR = 0,
  DHD_ERROR,
  DHD_ERROR_COM,
  DHD_ERROR_DHC_BUSY,
  DHD_ERROR_NO_DRIVER_FOUND,
  DHD_ERROR_NO_DEVICE_FOUND,
  DHD_ERROR_NOT_AVAILABLE,
  DHD_ERROR_TIMEOUT,
  DHD_ERROR_GEOMETRY,
  DHD_ERROR_EXPERT_MODE_DISABLED,
  DHD_ERROR_NOT_IMPLEMENTED,
  DHD_ERROR_OUT_OF_MEMORY,
  DHD_ERROR_DEVICE_NOT_READY,
  DHD_ERROR_FILE_NOT_FOUND,
  DHD_ERROR_CONFIGURATION,
  DHD_ERROR_INVALID_INDEX,
  DHD_ERROR_DEPRECATED,
  DHD_ERROR_NULL_ARGUMENT,
  DHD_ERROR_REDUNDANT_FAIL,
  DHD_ERROR_NOT_ENABLED,
  DHD_ERROR_DEVICE_IN_USE,
  DHD_ERROR_INVALID,
  DHD_ERROR_NO_REGULATION,  // from 3.10.0
};

// Device types (dhdGetSystemType).
inline constexpr int DHD_DEVICE_NONE = 0;
inline constexpr int DHD_DEVICE_OMEGA3 = 33;
inline constexpr int DHD_DEVICE_OMEGA33 = 34;
inline constexpr int DHD_DEVICE_OMEGA331 = 35;
inline constexpr int DHD_DEVICE_OMEGA33_LEFT = 36;
inline constexpr int DHD_DEVICE_OMEGA331_LEFT = 37;
inline constexpr int DHD_DEVICE_FALCON = 60;
inline constexpr int DHD_DEVICE_DELTA3 = 63;
inline constexpr int DHD_DEVICE_DELTA6 = 64;
inline constexpr int DHD_DEVICE_CONTROLLER = 81;
inline constexpr int DHD_DEVICE_CONTROLLER_HR = 82;
inline constexpr int DHD_DEVICE_CUSTOM = 91;
inline constexpr int DHD_DEVICE_SIGMA331 = 104;
inline constexpr int DHD_DEVICE_SIGMA331_LEFT = 105;
inline constexpr int DHD_DEVICE_SIGMA33P = 106;
inline constexpr int DHD_DEVICE_SIGMA33P_LEFT = 107;
// Newer devices, in the 3.17.5 header; the release that added each is not
// confirmed. 131/132 are read as right/left like 108/109 (not confirmed).
inline constexpr int DHD_DEVICE_LAMBDA331 = 108;
inline constexpr int DHD_DEVICE_LAMBDA331_LEFT = 109;
inline constexpr int DHD_DEVICE_LAMBDA6 = 131;
inline constexpr int DHD_DEVICE_LAMBDA6_LEFT = 132;
inline constexpr int DHD_DEVICE_LAMBDA3 = 203;
inline constexpr int DHD_DEVICE_SIGMA3 = 206;

inline constexpr unsigned char DHD_ON = 1;
inline constexpr unsigned char DHD_OFF = 0;

// Positive, non-error return values.
inline constexpr int DHD_TIMEGUARD = 1;        // data was recent enough: no new USB transfer
inline constexpr int DHD_MOTOR_SATURATED = 2;  // dhdSetForce: a motor reached its limit

// dhdGetStatus writes DHD_MAX_STATUS ints, and DHD_MAX_STATUS depends on
// the release (15, 16 or 17: dhd_release.hpp): the plugin passes a buffer
// of kStatusBufferEntries, more than any release writes, zero-filled.
inline constexpr int kStatusBufferEntries = 32;
inline constexpr int DHD_STATUS_POWER = 0;
inline constexpr int DHD_STATUS_CONNECTED = 1;
inline constexpr int DHD_STATUS_FORCE = 5;
inline constexpr int DHD_STATUS_ERROR = 9;
inline constexpr int DHD_STATUS_FORCEOFFCAUSE = 14;

// Why the device left FORCE mode (status[DHD_STATUS_FORCEOFFCAUSE]); 3.17.5
// renames these constants, with the same values.
inline constexpr int DHD_FORCEOFF_NONE = 0;
inline constexpr int DHD_FORCEOFF_BUTTON = 1;
inline constexpr int DHD_FORCEOFF_VELOCITY = 2;
inline constexpr int DHD_FORCEOFF_WATCHDOG = 3;
inline constexpr int DHD_FORCEOFF_SOFTWARE = 4;
inline constexpr int DHD_FORCEOFF_USBDISCN = 5;
inline constexpr int DHD_FORCEOFF_DEADMAN = 6;

// dhdSetWatchdog's unit: 125 us per count, one unsigned byte (the unit is
// from third-party binding docs, not a header: docs/forcedimension.md).
inline constexpr double kWatchdogTick_s = 125e-6;
inline constexpr int kWatchdogMaxTicks = 255;

extern "C" {
using GetDeviceCountFn = int();
using OpenFn = int();
using OpenIDFn = int(char id);
using OpenSerialFn = int(int serial);
using CloseFn = int(char id);
using GetSerialNumberFn = int(unsigned short* sn, char id);
using GetSystemTypeFn = int(char id);
using GetSystemNameFn = const char*(char id);
using HasFn = bool(char id);
using EnableForceFn = int(unsigned char val, char id);
using GetVector3Fn = int(double* x, double* y, double* z, char id);
using SetForceFn = int(double fx, double fy, double fz, char id);
using GetButtonMaskFn = unsigned int(char id);
using GetStatusFn = int(int* status, char id);  // writes the release's DHD_MAX_STATUS ints
using GetMaxForceFn = double(char id);
using SetWatchdogFn = int(unsigned char val, char id);  // expert: needs dhdEnableExpertMode
using ExpertModeFn = int();  // dhdEnableExpertMode / dhdDisableExpertMode: process-wide
using GetSDKVersionFn = void(int* major, int* minor, int* release, int* revision);
using ErrorGetLastFn = int();
using ErrorGetStrFn = const char*(int error);
}

}  // namespace haptic::plugins::forcedimension::dhd
