#include "haptic/bench/metrics/peak_force.hpp"

#include <algorithm>
#include <cmath>

namespace haptic::bench {

PeakForce peak_force(const ContactTrace& trace) {
  PeakForce out;
  const bool vec = trace.force_x_N.size() == trace.size();
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const double f = vec ? std::sqrt(trace.force_x_N[i] * trace.force_x_N[i] + trace.force_y_N[i] * trace.force_y_N[i] +
                                     trace.force_z_N[i] * trace.force_z_N[i])
                         : std::abs(trace.force_N[i]);
    out.peak_N = std::max(out.peak_N, f);
    if (trace.saturated[i] >= 0.5) ++out.saturated_ticks;
  }
  out.fraction_of_max = trace.max_force_N > 0 ? out.peak_N / trace.max_force_N : 0.0;
  return out;
}

}  // namespace haptic::bench
