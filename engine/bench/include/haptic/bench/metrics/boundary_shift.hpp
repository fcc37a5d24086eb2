#pragma once
// Boundary shift (seed §VI, eq. 7): how far outside the object's original
// boundary the force reached zero when the handle left contact, m (> 0 =
// the wall's zero-force point moved out of the object).
#include <span>

#include "haptic/bench/metrics/contact_trace.hpp"
#include "haptic/bench/metrics/pressing_paths.hpp"

namespace haptic::bench {

// For an episode that exits: the exit point is halfway between the
// penetration of its last touching tick and of the first free tick;
// the shift is minus that penetration. A plain spring gives 0 within half an
// encoder count. NaN when the episode does not exit.
double exit_boundary_shift(const ContactTrace& trace, const ContactEpisode& episode);

// The shift at the last exit (of `object` when >= 0); NaN when there is none.
double boundary_shift(const ContactTrace& trace, std::span<const ContactEpisode> episodes, int object = -1);

}  // namespace haptic::bench
