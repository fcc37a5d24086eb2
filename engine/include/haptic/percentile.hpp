#pragma once
// Nearest-rank percentiles of measured times (the driver's period error and
// tick cost, the collision benchmark): the smallest sample with at least a
// share q of the samples at or below it.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

namespace haptic {

// `sorted` ascending and not empty; q in [0, 1].
inline double nearest_rank(std::span<const double> sorted, double q) {
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::min(rank == 0 ? 0 : rank - 1, sorted.size() - 1)];
}

}  // namespace haptic
