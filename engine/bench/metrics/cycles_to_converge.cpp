#include "haptic/bench/statistics.hpp"
#include "haptic/bench/metrics/cycles_to_converge.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "haptic/bench/metrics/least_squares.hpp"

namespace haptic::bench {

std::optional<int> cycles_to_converge(std::span<const PathStiffness> paths, double desired, int object,
                                      const ConvergenceOptions& o) {
  std::vector<double> kd;
  for (const auto& p : paths)
    if (object < 0 || p.object == object) kd.push_back(p.secant_N_per_m);
  if (kd.empty() || !(desired > 0)) return std::nullopt;
  const std::size_t half = std::max<std::size_t>(1, o.smoothing) / 2;
  auto within = [&](std::size_t i) {
    const std::size_t lo = i >= half ? i - half : 0, hi = std::min(kd.size(), i + half + 1);
    const double m = median(std::span<const double>(kd.data() + lo, hi - lo));
    return std::abs(m - desired) <= o.tolerance * desired;
  };
  std::optional<int> first;
  for (std::size_t i = kd.size(); i-- > 0;) {
    if (!within(i)) break;
    first = static_cast<int>(i) + 1;
  }
  return first;
}

}  // namespace haptic::bench
