#include "haptic/bench/metrics/energy_generated.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "haptic/bench/metrics/least_squares.hpp"

namespace haptic::bench {

EnergyGenerated energy_generated(const ContactTrace& trace, std::span<const ContactEpisode> episodes,
                                 std::span<const PressingPath> paths) {
  EnergyGenerated out;
  const std::size_t n = trace.size();
  if (n == 0) return out;
  std::vector<double> w;
  if (trace.actuator_energy_J.size() == n) {
    w = trace.actuator_energy_J;
  } else {
    w.assign(n, 0.0);
    for (std::size_t i = 1; i < n; ++i) {
      const double e0 = trace.penetration_m[i - 1], e1 = trace.penetration_m[i];
      const double dw = (std::isfinite(e0) && std::isfinite(e1)) ? -trace.force_N[i - 1] * (e1 - e0) : 0.0;
      w[i] = w[i - 1] + dw;
    }
  }
  out.total_J = w.back();
  std::vector<double> index, cycle;
  for (std::size_t k = 0; k + 1 < paths.size(); ++k)
    if (paths[k].episode == paths[k + 1].episode) {
      const double dw = w[paths[k + 1].begin] - w[paths[k].begin];
      out.max_cycle_J = std::max(out.max_cycle_J, dw);
      index.push_back(static_cast<double>(cycle.size()));
      cycle.push_back(dw);
    }
  out.per_cycle_trend_J = cycle.size() >= 3 ? least_squares_slope(index, cycle, 0, cycle.size())
                                            : std::numeric_limits<double>::quiet_NaN();
  for (const auto& ep : episodes) {
    const double before = ep.begin > 0 ? w[ep.begin - 1] : 0.0;
    out.per_contact_J.push_back(w[std::min(ep.end, n - 1)] - before);
    if (ep.from_free_space && ep.exits) out.max_contact_J = std::max(out.max_contact_J, w[ep.end] - before);
  }
  return out;
}

}  // namespace haptic::bench
