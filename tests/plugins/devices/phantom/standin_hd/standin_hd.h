/* The project's stand-in for OpenHaptics' libHD.so, for tests without a
 * Phantom: the HD functions the phantom plugin uses, with the vendor's names,
 * signatures and constant values, backed by a small mass-damper simulation
 * and a scheduler thread of its own; plus standin_* hooks for tests to shape
 * the device and inject faults. Units as the HD's: mm, mm/s, N.
 *
 * It plays an OpenHaptics release: HD_VERSION answers it (the releases the
 * plugin supports share these declarations). Declared without OpenHaptics'
 * stdcall attribute, which x86-64 ignores: like the plugin, right on x86-64
 * only (the plugin refuses to build for 32-bit x86). */
#pragma once

#define STANDIN_API __attribute__((visibility("default")))

#ifdef __cplusplus
extern "C" {
#endif

typedef unsigned int HHD;
typedef unsigned int HDenum;
typedef unsigned int HDerror;
typedef unsigned int HDCallbackCode;
typedef double HDdouble;
typedef int HDint;
typedef unsigned short HDushort;
typedef unsigned long HDulong;
typedef const char* HDstring;
typedef unsigned long HDSchedulerHandle;
typedef HDCallbackCode (*HDSchedulerCallback)(void* pUserData);

typedef struct {
  HDerror errorCode;
  int internalErrorCode;
  HHD hHD;
} HDErrorInfo;

#define HD_SUCCESS 0x0000
#define HD_CALLBACK_DONE 0
#define HD_CALLBACK_CONTINUE 1
#define HD_MIN_SCHEDULER_PRIORITY 0
#define HD_DEFAULT_SCHEDULER_PRIORITY 32767
#define HD_MAX_SCHEDULER_PRIORITY 65535
#define HD_INVALID_HANDLE 0xFFFFFFFF

#define HD_CURRENT_BUTTONS 0x2000
#define HD_CURRENT_SAFETY_SWITCH 0x2001
#define HD_CURRENT_ENCODER_VALUES 0x2010
#define HD_CURRENT_POSITION 0x2050
#define HD_CURRENT_VELOCITY 0x2051
#define HD_CURRENT_TRANSFORM 0x2052
#define HD_LAST_POSITION 0x2250
#define HD_LAST_TRANSFORM 0x2252
#define HD_VERSION 0x2500
#define HD_DEVICE_MODEL_TYPE 0x2501
#define HD_DEVICE_SERIAL_NUMBER 0x2504
#define HD_MAX_WORKSPACE_DIMENSIONS 0x2550
#define HD_USABLE_WORKSPACE_DIMENSIONS 0x2551
#define HD_INPUT_DOF 0x2553
#define HD_OUTPUT_DOF 0x2554
#define HD_CALIBRATION_STYLE 0x2555
#define HD_UPDATE_RATE 0x2600
#define HD_INSTANTANEOUS_UPDATE_RATE 0x2601
#define HD_NOMINAL_MAX_STIFFNESS 0x2602
#define HD_NOMINAL_MAX_FORCE 0x2603
#define HD_NOMINAL_MAX_CONTINUOUS_FORCE 0x2604
#define HD_MOTOR_TEMPERATURE 0x2605
#define HD_SOFTWARE_VELOCITY_LIMIT 0x2606
#define HD_SOFTWARE_FORCE_IMPULSE_LIMIT 0x2607
#define HD_FORCE_RAMPING_RATE 0x2608
#define HD_NOMINAL_MAX_DAMPING 0x2609
#define HD_CURRENT_FORCE 0x2700
#define HD_CURRENT_TORQUE 0x2701
#define HD_LAST_FORCE 0x2800

#define HD_FORCE_OUTPUT 0x4000
#define HD_MAX_FORCE_CLAMPING 0x4001
#define HD_FORCE_RAMPING 0x4002
#define HD_SOFTWARE_FORCE_LIMIT 0x4003
#define HD_ONE_FRAME_LIMIT 0x4004

#define HD_CALIBRATION_OK 0x5000
#define HD_CALIBRATION_NEEDS_UPDATE 0x5001
#define HD_CALIBRATION_NEEDS_MANUAL_INPUT 0x5002
#define HD_CALIBRATION_ENCODER_RESET (1 << 0)
#define HD_CALIBRATION_AUTO (1 << 1)
#define HD_CALIBRATION_INKWELL (1 << 2)

#define HD_INVALID_ENUM 0x0100
#define HD_INVALID_VALUE 0x0101
#define HD_INVALID_OPERATION 0x0102
#define HD_INVALID_INPUT_TYPE 0x0103
#define HD_BAD_HANDLE 0x0104
#define HD_WARM_MOTORS 0x0200
#define HD_EXCEEDED_MAX_FORCE 0x0201
#define HD_EXCEEDED_MAX_FORCE_IMPULSE 0x0202
#define HD_EXCEEDED_MAX_VELOCITY 0x0203
#define HD_FORCE_ERROR 0x0204
#define HD_DEVICE_FAULT 0x0300
#define HD_DEVICE_ALREADY_INITIATED 0x0301
#define HD_COMM_ERROR 0x0302
#define HD_COMM_CONFIG_ERROR 0x0303
#define HD_TIMER_ERROR 0x0304
#define HD_ILLEGAL_BEGIN 0x0400
#define HD_ILLEGAL_END 0x0401
#define HD_FRAME_ERROR 0x0402
#define HD_INVALID_PRIORITY 0x0500
#define HD_SCHEDULER_FULL 0x0501
#define HD_INVALID_LICENSE 0x0600

/* The HD API (the subset the phantom plugin resolves). */
STANDIN_API HHD hdInitDevice(HDstring pConfigName);
STANDIN_API void hdDisableDevice(HHD hHD);
STANDIN_API void hdMakeCurrentDevice(HHD hHD);
STANDIN_API HHD hdGetCurrentDevice(void);
STANDIN_API void hdBeginFrame(HHD hHD);
STANDIN_API void hdEndFrame(HHD hHD);
STANDIN_API HDErrorInfo hdGetError(void);
STANDIN_API HDstring hdGetErrorString(HDerror errorCode);
STANDIN_API void hdEnable(HDenum cap);
STANDIN_API void hdDisable(HDenum cap);
STANDIN_API void hdGetDoublev(HDenum pname, HDdouble* params);
STANDIN_API void hdGetIntegerv(HDenum pname, HDint* params);
STANDIN_API HDstring hdGetString(HDenum pname);
STANDIN_API void hdSetDoublev(HDenum pname, const HDdouble* params);
STANDIN_API HDenum hdCheckCalibration(void);
#ifndef STANDIN_OMIT_UPDATE_CALIBRATION
STANDIN_API void hdUpdateCalibration(HDenum style);
#endif
STANDIN_API void hdStartScheduler(void);
STANDIN_API void hdStopScheduler(void);
STANDIN_API void hdSetSchedulerRate(HDulong nRate);
STANDIN_API void hdScheduleSynchronous(HDSchedulerCallback pCallback, void* pUserData,
                                       HDushort nPriority);
STANDIN_API HDSchedulerHandle hdScheduleAsynchronous(HDSchedulerCallback pCallback,
                                                     void* pUserData, HDushort nPriority);
STANDIN_API void hdUnschedule(HDSchedulerHandle hHandle);

/* Test hooks. */
/* Back to a fresh, closed device, playing the OpenHaptics release in
 * $HAPTIC_STANDIN_HD_RELEASE, else "3.30". */
STANDIN_API void standin_reset(void);
/* What hdGetString(HD_VERSION) answers from now on ("3.30", "3.4.0", any
 * text); null: it fails with HD_INVALID_ENUM. */
STANDIN_API void standin_set_release(const char* release);
/* The error `code` is raised at the hdEndFrame `after_frames` frames from
 * now (0 = the next one); the device then switches its forces off. */
STANDIN_API void standin_inject_error(HDerror code, unsigned long after_frames);
/* The next hdSetSchedulerRate answers `code` (HD_TIMER_ERROR ...). */
STANDIN_API void standin_inject_rate_error(HDerror code);
/* hdCheckCalibration answers `status`; NEEDS_UPDATE turns OK after
 * `updates_needed` hdUpdateCalibration calls. */
STANDIN_API void standin_set_calibration(HDenum status, int updates_needed);
STANDIN_API void standin_set_calibration_styles(HDint styles);
STANDIN_API void standin_set_device_name(const char* name);
STANDIN_API void standin_set_nominal(double max_force_N, double continuous_force_N);
STANDIN_API void standin_set_supported_rates(const unsigned long* rates_hz, int count);
/* Tip dynamics: m a = F_device + F_external - b v (SI: kg, N*s/m, N). */
STANDIN_API void standin_set_dynamics(double mass_kg, double damping_N_s_per_m,
                                      const double external_force_N[3]);
STANDIN_API void standin_set_state(const double position_mm[3], const double velocity_mm_s[3]);
STANDIN_API void standin_set_buttons(int buttons);
STANDIN_API void standin_freeze(int frozen); /* 1: the tip does not move */
/* Back the tip with a haptic::Device* (the simulated device plugin's, open
 * and with forces enabled); null: the stand-in's own mass-damper. */
STANDIN_API void standin_attach_device(void* haptic_device);
/* 1: the tip stays put until an asynchronous (servo) callback is scheduled,
 * so the ticks open() spends calibrating do not move it. */
STANDIN_API void standin_hold_until_servo(int hold);
/* Run the scheduler as fast as possible (1) or at its rate in real time (0). */
STANDIN_API void standin_set_free_running(int free_running);

STANDIN_API void standin_output_force(double force_N[3]);    /* at the motors now */
STANDIN_API void standin_commanded_force(double force_N[3]); /* last HD_CURRENT_FORCE set */
STANDIN_API void standin_position(double position_mm[3]);
STANDIN_API int standin_forces_enabled(void);
STANDIN_API int standin_clamping_enabled(void);
STANDIN_API int standin_device_open(void);
STANDIN_API int standin_scheduler_running(void);
STANDIN_API int standin_callbacks_scheduled(void);
STANDIN_API unsigned long standin_scheduler_rate(void);
STANDIN_API unsigned long long standin_ticks(void);
STANDIN_API unsigned long long standin_frames(void);
STANDIN_API int standin_calibration_updates(void);
STANDIN_API HDulong standin_last_priority(void); /* of the last async schedule */

#ifdef __cplusplus
}
#endif
