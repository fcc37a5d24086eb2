#include "haptic/bench/metrics/exit_force_jump.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace haptic::bench {

ExitForceJump exit_force_jump(const ContactTrace& trace, std::span<const ContactEpisode> episodes, int object) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ExitForceJump out{nan, nan};
  for (const auto& ep : episodes) {
    if (!ep.exits || ep.end == 0 || (object >= 0 && ep.object != object)) continue;
    const double f = std::abs(trace.force_N[ep.end - 1]);
    out.last_N = f;
    out.max_N = std::isnan(out.max_N) ? f : std::max(out.max_N, f);
  }
  return out;
}

}  // namespace haptic::bench
