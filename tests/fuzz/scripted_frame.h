/* One servo frame as a scripted vendor library saw it (scripted_hd.h,
 * scripted_dhd.h), in that library's units and axes. */
#pragma once

typedef struct {
  double force[3];    /* the force the plugin set in the frame */
  int force_set;      /* whether it set one */
  int poisoned;       /* the frame handed out a poisoned reading before the force was set */
  double position[3]; /* the position it handed out */
} ScriptedFrame;
