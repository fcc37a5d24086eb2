#pragma once
// Exit force jump (seed §VI): the force that drops to zero in one tick when
// the handle leaves contact, N. Plain SFA drops its whole offset; a spring
// or extended SFA drops about one encoder count of force.
#include <span>

#include "haptic/bench/metrics/contact_trace.hpp"
#include "haptic/bench/metrics/pressing_paths.hpp"

namespace haptic::bench {

struct ExitForceJump {
  double last_N;  // at the last exit (NaN when none)
  double max_N;   // largest over all exits (NaN when none)
};

// The normal force of the last touching tick of each exiting episode (the
// next tick applies none), of `object` when >= 0.
ExitForceJump exit_force_jump(const ContactTrace& trace, std::span<const ContactEpisode> episodes,
                              int object = -1);

}  // namespace haptic::bench
