/* The project's stand-in for Force Dimension's libdhd.so, for tests without
 * a device: the DHD functions the forcedimension plugin uses, with the
 * vendor's names, signatures and constant values, backed by up to 8 simulated
 * devices (or by a haptic::Device for end-to-end runs); plus standin_* hooks
 * for tests to shape the devices and inject faults. Units as the DHD's: m,
 * m/s, N, in the DHD frame (x toward the operator, y right, z up).
 *
 * It plays one SDK release at a time (standin_release.hpp): the one in
 * $HAPTIC_STANDIN_DHD_RELEASE when it resets (at load and at standin_reset),
 * or the one standin_set_release() names, else the newest this build plays.
 * The release decides what dhdGetSDKVersion reports, how many status ints
 * dhdGetStatus writes (all of them, whatever the caller's buffer) and which
 * error codes exist. dhdSetWatchdog needs expert mode, as in every release.
 * Built with STANDIN_DHD_LEGACY it has no dhdGetMaxForce and plays the
 * releases without it (3.7.1 and older). */
#pragma once

#define STANDIN_API __attribute__((visibility("default")))

#ifdef __cplusplus
extern "C" {
#else
#include <stdbool.h>
#endif

/* Error codes (enum dhd_errors), as the plugin's dhd_api.hpp. */
#define DHD_NO_ERROR 0
#define DHD_ERROR 1
#define DHD_ERROR_COM 2
#define DHD_ERROR_NO_DEVICE_FOUND 5
#define DHD_ERROR_NOT_AVAILABLE 6
#define DHD_ERROR_TIMEOUT 7
#define DHD_ERROR_EXPERT_MODE_DISABLED 9
#define DHD_ERROR_INVALID_INDEX 15
#define DHD_ERROR_DEVICE_IN_USE 20
#define DHD_ERROR_INVALID 21
#define DHD_ERROR_NO_REGULATION 22 /* from 3.10.0 */

#define DHD_DEVICE_OMEGA3 33
#define DHD_DEVICE_OMEGA331 35
#define DHD_DEVICE_SIGMA331 104
#define DHD_ON 1
#define DHD_OFF 0
#define DHD_MOTOR_SATURATED 2
#define DHD_STATUS_POWER 0
#define DHD_STATUS_CONNECTED 1
#define DHD_STATUS_FORCE 5
#define DHD_STATUS_FORCEOFFCAUSE 14
#define DHD_STATUS_AXISCHECKED 16 /* from 3.11 */
#define DHD_FORCEOFF_NONE 0
#define DHD_FORCEOFF_BUTTON 1
#define DHD_FORCEOFF_WATCHDOG 3
#define DHD_FORCEOFF_USBDISCN 5

/* The DHD API (the subset the forcedimension plugin resolves). */
STANDIN_API int dhdGetDeviceCount(void);
STANDIN_API int dhdOpen(void);
STANDIN_API int dhdOpenID(char ID);
STANDIN_API int dhdOpenSerial(int serial);
STANDIN_API int dhdClose(char ID);
STANDIN_API int dhdGetSerialNumber(unsigned short* sn, char ID);
STANDIN_API int dhdGetSystemType(char ID);
STANDIN_API const char* dhdGetSystemName(char ID);
STANDIN_API bool dhdHasWrist(char ID);
STANDIN_API int dhdEnableForce(unsigned char val, char ID);
STANDIN_API int dhdGetPosition(double* px, double* py, double* pz, char ID);
STANDIN_API int dhdGetLinearVelocity(double* vx, double* vy, double* vz, char ID);
STANDIN_API int dhdSetForce(double fx, double fy, double fz, char ID);
STANDIN_API unsigned int dhdGetButtonMask(char ID);
/* Writes the release's DHD_MAX_STATUS ints: 15, 16 or 17. */
STANDIN_API int dhdGetStatus(int status[], char ID);
#ifndef STANDIN_DHD_LEGACY
STANDIN_API double dhdGetMaxForce(char ID);
#endif
#ifndef STANDIN_OMIT_SET_WATCHDOG
STANDIN_API int dhdSetWatchdog(unsigned char val, char ID); /* expert mode only */
#endif
STANDIN_API int dhdEnableExpertMode(void);
STANDIN_API int dhdDisableExpertMode(void);
STANDIN_API void dhdGetSDKVersion(int* major, int* minor, int* release, int* revision);
STANDIN_API int dhdErrorGetLast(void);
STANDIN_API const char* dhdErrorGetStr(int error);

/* Test hooks. Devices are numbered 0..count-1 (the DHD's IDs here). */
/* One closed omega.3, serial 11001, 12 N limit; expert mode off; the
 * release from $HAPTIC_STANDIN_DHD_RELEASE (abort if this build cannot play
 * it), else the build's newest. */
STANDIN_API void standin_reset(void);
/* Plays `release` ("3.11.1", "3.11.1.4321") from now on: 0, or -1 (nothing
 * changed) when it is not a release or this build cannot play it. */
STANDIN_API int standin_set_release(const char* release);
STANDIN_API int standin_status_entries(void); /* what dhdGetStatus writes now */
STANDIN_API int standin_expert_mode(void);    /* 1 while expert mode is on */
/* The next dhdEnableExpertMode fails with `code`, yet turns expert mode on
 * (a failed call leaves the SDK's state unknown). */
STANDIN_API void standin_fail_expert_mode(int code);
/* dhdSetWatchdog calls refused for want of expert mode. */
STANDIN_API unsigned long standin_watchdog_refusals(void);
STANDIN_API void standin_set_device_count(int count); /* 0..8; new ones are omega.3s */
STANDIN_API void standin_set_device(int index, int serial, int type, const char* name,
                                    int has_wrist);
/* The SDK's force limit of device `index` (dhdGetMaxForce); negative = none. */
STANDIN_API void standin_set_max_force(int index, double max_force_N);
STANDIN_API void standin_set_state(int index, const double position_m[3],
                                   const double velocity_m_s[3]);
STANDIN_API void standin_set_buttons(int index, unsigned int mask);
/* Device lost: after `after_calls` more position/force calls, every call on
 * it fails with DHD_ERROR_COM and its status shows forces off (USB). */
STANDIN_API void standin_lose_device(int index, unsigned long after_calls);
/* dhdSetForce answers DHD_MOTOR_SATURATED (1) or 0 from now on. */
STANDIN_API void standin_saturate(int index, int saturated);
/* The device leaves FORCE mode by itself with `cause` (DHD_FORCEOFF_*):
 * DHD_FORCEOFF_WATCHDOG is a watchdog expiry, _BUTTON the force button. */
STANDIN_API void standin_force_off(int index, int cause);
/* The next dhdSetForce on `index` fails with `code` (any code: a device
 * may answer one its release's header does not have). */
STANDIN_API void standin_fail_next_set_force(int index, int code);
/* Back device 0's handle with a haptic::Device* (open, forces enabled; in
 * the engine's frame): dhdGetPosition reads it, each dhdSetForce with forces
 * on writes it the output force and advances it `period_s`. Null: the static handle. */
STANDIN_API void standin_attach_device(void* haptic_device, double period_s);

STANDIN_API void standin_output_force(int index, double force_N[3]); /* at the motors now */
STANDIN_API void standin_commanded_force(int index, double force_N[3]); /* last dhdSetForce */
STANDIN_API int standin_device_open(int index);
STANDIN_API int standin_forces_enabled(int index);
STANDIN_API int standin_watchdog(int index); /* last dhdSetWatchdog value, -1 = never set */
STANDIN_API unsigned long standin_set_force_calls(int index);
/* dhdSetForce calls whose force exceeded the device's limit (it clamped them). */
STANDIN_API unsigned long standin_exceeded_calls(int index);

#ifdef __cplusplus
}
#endif
