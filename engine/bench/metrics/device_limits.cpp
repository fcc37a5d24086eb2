#include "haptic/bench/metrics/device_limits.hpp"

#include <algorithm>
#include <cmath>

namespace haptic::bench {

std::vector<std::string> DeviceLimits::flags() const {
  std::vector<std::string> out;
  if (force_limited) out.emplace_back("force_limited");
  if (through_object) out.emplace_back("through_object");
  return out;
}

DeviceLimits device_limits(const ContactTrace& trace, std::span<const double> desired_stiffness,
                           const DeviceLimitOptions& o) {
  DeviceLimits d;
  std::vector<double> depth_limit(desired_stiffness.size(), 0.0);
  const double critical = trace.damping_N_s_per_m > 0 ? 2.0 * trace.damping_N_s_per_m / trace.period_s : 0.0;
  for (std::size_t k = 0; k < desired_stiffness.size(); ++k) {
    double softest = desired_stiffness[k];
    if (critical > 0) softest = std::min(softest, o.softest_share_of_critical * critical);
    if (softest > 0 && trace.max_force_N > 0) depth_limit[k] = trace.max_force_N / softest;
  }
  for (std::size_t i = 0; i < trace.size(); ++i) {
    if (trace.touching[i] < 0.5) continue;
    if (trace.saturated[i] > 0.5) d.limited_s += trace.period_s;
    const double e = trace.penetration_m[i];
    if (!(e > d.deepest_m)) continue;
    d.deepest_m = e;
    const int obj = trace.object[i];
    if (obj >= 0 && static_cast<std::size_t>(obj) < depth_limit.size()) d.through_depth_m = depth_limit[obj];
  }
  d.force_limited = d.limited_s >= o.sustained_s;
  d.through_object = d.through_depth_m > 0 && d.deepest_m > d.through_depth_m;
  return d;
}

}  // namespace haptic::bench
