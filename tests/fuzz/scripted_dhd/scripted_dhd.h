/* A libdhd.so for fuzzing the forcedimension plugin's boundary: every value
 * the DHD hands back (the SDK release, device IDs, positions, status
 * arrays, limits, strings, error codes) comes from a byte script
 * (../script_reader.hpp), so one script always gives the same run. The DHD
 * functions are those of tests/plugins/devices/forcedimension/standin_dhd/
 * standin_dhd.h (the vendor's names, signatures and constants).
 *
 * A nominal answer (control byte c < 0xC0; 0 once the script is used up) is
 * what a healthy omega.3 would give; for dhdGetSDKVersion, the release c
 * picks (c = 0: 3.17.5; others the plugin supports or refuses). dhdGetStatus
 * writes the whole array of the release reported: 15, 16 or 17 ints as that
 * release's header says, 64 for a release newer than any header or not a
 * release at all, so a plugin that accepts one overruns its buffer (ASan).
 * dhdSetWatchdog outside expert mode is a misuse, as the SDK refuses it.
 * Units as the DHD's: m, m/s, N, in its frame (x toward the operator, y
 * right, z up). */
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "scripted_frame.h"

#define SCRIPTED_DHD_API __attribute__((visibility("default")))

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  int device_open;
  int forces_enabled;   /* dhdEnableForce(DHD_ON) answered 0, not switched off since */
  int expert_mode_left; /* dhdEnableExpertMode called last, without dhdDisableExpertMode */
  /* The current servo frame (see scripted_dhd_begin_frame): the force it
   * set (dhdSetForce, N), the position it handed out (m), and whether it
   * handed out a poisoned reading (a position or velocity that is not
   * finite, a failed position, velocity or status call, or a status without
   * FORCE) before the force was set. In the DHD's axes. */
  ScriptedFrame frame;
  char misuse[160]; /* the first misuse of the API ("" if none) */
} ScriptedDhdReport;

/* Back to a closed device with a fresh script (copied; may be empty). */
SCRIPTED_DHD_API void scripted_dhd_begin(const uint8_t* script, size_t size);
/* A new servo frame: the next calls are that frame's. */
SCRIPTED_DHD_API void scripted_dhd_begin_frame(void);
SCRIPTED_DHD_API void scripted_dhd_report(ScriptedDhdReport* out);

#ifdef __cplusplus
}
#endif
