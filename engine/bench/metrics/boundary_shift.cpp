#include "haptic/bench/metrics/boundary_shift.hpp"

#include <limits>

namespace haptic::bench {

double exit_boundary_shift(const ContactTrace& trace, const ContactEpisode& ep) {
  if (!ep.exits || ep.end == 0 || ep.end >= trace.size()) return std::numeric_limits<double>::quiet_NaN();
  return -0.5 * (trace.penetration_m[ep.end - 1] + trace.penetration_m[ep.end]);
}

double boundary_shift(const ContactTrace& trace, std::span<const ContactEpisode> episodes, int object) {
  for (std::size_t k = episodes.size(); k-- > 0;)
    if (episodes[k].exits && (object < 0 || episodes[k].object == object))
      return exit_boundary_shift(trace, episodes[k]);
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace haptic::bench
