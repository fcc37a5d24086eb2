/* A libHD.so for fuzzing the phantom plugin's boundary: every value the HD
 * hands back (positions, limits, strings, error codes, calibration status,
 * handles) comes from a byte script, and the scheduler runs only when the
 * harness says so, on the harness's thread, so one script always gives the
 * same run. The HD functions are those of tests/plugins/devices/phantom/
 * standin_hd/standin_hd.h (the vendor's names, signatures and constants).
 *
 * The script (../script_reader.hpp): each answer reads one control byte c
 * (0 once the script is used up, so a short script is a healthy device):
 *   c <  0xC0  the answer a healthy Premium 1.5 would give; for HD_VERSION,
 *              the OpenHaptics release c picks (c = 0: "3.30"; others the
 *              plugin supports, refuses, or reads in another spelling);
 *   c <  0xE0  a special value (NaN, +-Inf, +-0, +-1e300, a denormal, a
 *              huge or negative number; an error code; NULL) picked by the
 *              next byte;
 *   c >= 0xE0  the raw bytes that follow, as the value's own type.
 * Arrays (a position) read one control byte per element. Units as the
 * HD's: mm, mm/s, N. */
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "scripted_frame.h"

#define SCRIPTED_HD_API __attribute__((visibility("default")))

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  int device_open;
  int scheduler_running;
  int force_output;          /* hdEnable(HD_FORCE_OUTPUT) and not disabled since */
  int callbacks_scheduled;   /* asynchronous ones */
  unsigned long long frames; /* servo frames run by scripted_hd_servo_frame() */
  /* The last servo frame: the force it set (HD_CURRENT_FORCE, N), the
   * position it handed out (mm), and whether it handed out a poisoned
   * reading (a position or velocity that is not finite, or an error code). */
  ScriptedFrame frame;
  /* The first misuse of the API, e.g. a force set outside a frame ("" if none). */
  char misuse[160];
} ScriptedHdReport;

/* Back to a closed device with a fresh script (copied; may be empty). */
SCRIPTED_HD_API void scripted_hd_begin(const uint8_t* script, size_t size);
/* Runs every scheduled asynchronous callback once, as one servo frame of
 * the HD scheduler; those that return HD_CALLBACK_DONE are unscheduled.
 * Returns how many ran (0 when the scheduler is stopped). */
SCRIPTED_HD_API int scripted_hd_servo_frame(void);
SCRIPTED_HD_API void scripted_hd_report(ScriptedHdReport* out);

#ifdef __cplusplus
}
#endif
