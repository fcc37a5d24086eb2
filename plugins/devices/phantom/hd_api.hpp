#pragma once
// The part of OpenHaptics' HD C API this plugin uses: types, constants and
// function signatures, declared here so the plugin builds without the SDK.
// Values as in the vendor's Linux headers (OpenHaptics 3.0 and 3.30 agree);
// see docs/phantom.md. Units on the HD side: mm, mm/s, N, N/mm, N*s/mm.

// The HD's calling convention: OpenHaptics' hdExport.h declares HDAPIENTRY
// and HDCALLBACK __attribute__((stdcall)) on Linux. x86-64 ignores the
// attribute, so the plain declarations below are right there; on 32-bit x86
// they would not be (caller and callee would disagree on who pops the
// arguments), and no 32-bit libHD.so was available to test a stdcall
// variant against.
#if defined(__i386__)
#error "The phantom plugin does not support 32-bit x86: OpenHaptics' HD API is stdcall there, and the plugin's HD declarations (hd_api.hpp) are neither stdcall nor tested against a 32-bit libHD.so. Build for x86-64, or see docs/phantom.md."
#endif

namespace haptic::plugins::phantom::hd {

using HHD = unsigned int;
using HDenum = unsigned int;
using HDerror = unsigned int;
using HDCallbackCode = unsigned int;
using HDdouble = double;
using HDint = int;
using HDushort = unsigned short;
using HDulong = unsigned long;
using HDstring = const char*;
using HDSchedulerHandle = unsigned long;  // 64 bits on Linux: never store it in 32
using HDSchedulerCallback = HDCallbackCode (*)(void* user_data);

struct HDErrorInfo {
  HDerror errorCode;
  int internalErrorCode;  // vendor / driver specific detail
  HHD hHD;
};

inline constexpr HDerror HD_SUCCESS = 0x0000;
inline constexpr HDCallbackCode HD_CALLBACK_DONE = 0;
inline constexpr HDCallbackCode HD_CALLBACK_CONTINUE = 1;
inline constexpr HDushort HD_MIN_SCHEDULER_PRIORITY = 0;
inline constexpr HDushort HD_DEFAULT_SCHEDULER_PRIORITY = 32767;
inline constexpr HDushort HD_MAX_SCHEDULER_PRIORITY = 65535;
inline constexpr HHD HD_INVALID_HANDLE = 0xFFFFFFFF;

// State, identification and limits (hdGet*/hdSet* parameters).
inline constexpr HDenum HD_CURRENT_BUTTONS = 0x2000;
inline constexpr HDenum HD_CURRENT_SAFETY_SWITCH = 0x2001;
inline constexpr HDenum HD_CURRENT_ENCODER_VALUES = 0x2010;
inline constexpr HDenum HD_CURRENT_POSITION = 0x2050;   // mm
inline constexpr HDenum HD_CURRENT_VELOCITY = 0x2051;   // mm/s
inline constexpr HDenum HD_CURRENT_TRANSFORM = 0x2052;  // 4x4, column-major, mm
inline constexpr HDenum HD_LAST_POSITION = 0x2250;
inline constexpr HDenum HD_LAST_TRANSFORM = 0x2252;
inline constexpr HDenum HD_VERSION = 0x2500;
inline constexpr HDenum HD_DEVICE_MODEL_TYPE = 0x2501;
inline constexpr HDenum HD_DEVICE_SERIAL_NUMBER = 0x2504;
inline constexpr HDenum HD_MAX_WORKSPACE_DIMENSIONS = 0x2550;
inline constexpr HDenum HD_USABLE_WORKSPACE_DIMENSIONS = 0x2551;
inline constexpr HDenum HD_INPUT_DOF = 0x2553;
inline constexpr HDenum HD_OUTPUT_DOF = 0x2554;
inline constexpr HDenum HD_CALIBRATION_STYLE = 0x2555;
inline constexpr HDenum HD_UPDATE_RATE = 0x2600;
inline constexpr HDenum HD_INSTANTANEOUS_UPDATE_RATE = 0x2601;
inline constexpr HDenum HD_NOMINAL_MAX_STIFFNESS = 0x2602;         // N/mm
inline constexpr HDenum HD_NOMINAL_MAX_FORCE = 0x2603;             // N
inline constexpr HDenum HD_NOMINAL_MAX_CONTINUOUS_FORCE = 0x2604;  // N
inline constexpr HDenum HD_MOTOR_TEMPERATURE = 0x2605;
inline constexpr HDenum HD_SOFTWARE_VELOCITY_LIMIT = 0x2606;
inline constexpr HDenum HD_SOFTWARE_FORCE_IMPULSE_LIMIT = 0x2607;
inline constexpr HDenum HD_FORCE_RAMPING_RATE = 0x2608;
inline constexpr HDenum HD_NOMINAL_MAX_DAMPING = 0x2609;  // N*s/mm
inline constexpr HDenum HD_CURRENT_FORCE = 0x2700;        // N
inline constexpr HDenum HD_CURRENT_TORQUE = 0x2701;       // N*mm (deprecated)
inline constexpr HDenum HD_LAST_FORCE = 0x2800;

// hdEnable / hdDisable capabilities.
inline constexpr HDenum HD_FORCE_OUTPUT = 0x4000;
inline constexpr HDenum HD_MAX_FORCE_CLAMPING = 0x4001;
inline constexpr HDenum HD_FORCE_RAMPING = 0x4002;
inline constexpr HDenum HD_SOFTWARE_FORCE_LIMIT = 0x4003;
inline constexpr HDenum HD_ONE_FRAME_LIMIT = 0x4004;

// Calibration status (hdCheckCalibration) and styles (HD_CALIBRATION_STYLE bits).
inline constexpr HDenum HD_CALIBRATION_OK = 0x5000;
inline constexpr HDenum HD_CALIBRATION_NEEDS_UPDATE = 0x5001;
inline constexpr HDenum HD_CALIBRATION_NEEDS_MANUAL_INPUT = 0x5002;
inline constexpr HDint HD_CALIBRATION_ENCODER_RESET = 1 << 0;
inline constexpr HDint HD_CALIBRATION_AUTO = 1 << 1;
inline constexpr HDint HD_CALIBRATION_INKWELL = 1 << 2;

// Error codes (HDErrorInfo::errorCode).
inline constexpr HDerror HD_INVALID_ENUM = 0x0100;
inline constexpr HDerror HD_INVALID_VALUE = 0x0101;
inline constexpr HDerror HD_INVALID_OPERATION = 0x0102;
inline constexpr HDerror HD_INVALID_INPUT_TYPE = 0x0103;
inline constexpr HDerror HD_BAD_HANDLE = 0x0104;
inline constexpr HDerror HD_WARM_MOTORS = 0x0200;
inline constexpr HDerror HD_EXCEEDED_MAX_FORCE = 0x0201;
inline constexpr HDerror HD_EXCEEDED_MAX_FORCE_IMPULSE = 0x0202;
inline constexpr HDerror HD_EXCEEDED_MAX_VELOCITY = 0x0203;
inline constexpr HDerror HD_FORCE_ERROR = 0x0204;
inline constexpr HDerror HD_DEVICE_FAULT = 0x0300;
inline constexpr HDerror HD_DEVICE_ALREADY_INITIATED = 0x0301;
inline constexpr HDerror HD_COMM_ERROR = 0x0302;
inline constexpr HDerror HD_COMM_CONFIG_ERROR = 0x0303;
inline constexpr HDerror HD_TIMER_ERROR = 0x0304;
inline constexpr HDerror HD_ILLEGAL_BEGIN = 0x0400;
inline constexpr HDerror HD_ILLEGAL_END = 0x0401;
inline constexpr HDerror HD_FRAME_ERROR = 0x0402;
inline constexpr HDerror HD_INVALID_PRIORITY = 0x0500;
inline constexpr HDerror HD_SCHEDULER_FULL = 0x0501;
inline constexpr HDerror HD_INVALID_LICENSE = 0x0600;

// Function types, resolved by name from libHD.so (C linkage, no mangling).
using InitDeviceFn = HHD(HDstring config_name);
using DeviceFn = void(HHD);
using GetCurrentDeviceFn = HHD();
using GetErrorFn = HDErrorInfo();
using GetErrorStringFn = HDstring(HDerror);
using EnableFn = void(HDenum);
using GetDoublevFn = void(HDenum, HDdouble*);
using GetIntegervFn = void(HDenum, HDint*);
using GetStringFn = HDstring(HDenum);
using SetDoublevFn = void(HDenum, const HDdouble*);
using CheckCalibrationFn = HDenum();
using UpdateCalibrationFn = void(HDenum style);
using VoidFn = void();
using SetSchedulerRateFn = void(HDulong hz);
using ScheduleSynchronousFn = void(HDSchedulerCallback, void*, HDushort priority);
using ScheduleAsynchronousFn = HDSchedulerHandle(HDSchedulerCallback, void*, HDushort priority);
using UnscheduleFn = void(HDSchedulerHandle);

}  // namespace haptic::plugins::phantom::hd
