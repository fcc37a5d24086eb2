#pragma once
// The statistics every part of the benchmark shares: medians and quantiles
// of measured values, and the interval of a proportion. (Nearest-rank
// percentiles of timings are the core's, haptic/percentile.hpp.)
#include <cstddef>
#include <span>
#include <utility>

namespace haptic::bench {

// Median of the finite values (NaN when there are none).
double median(std::span<const double> values);

// Quantile q of `sorted` (ascending, not empty) by linear interpolation
// between order statistics.
double interpolated_quantile(std::span<const double> sorted, double q);

// Wilson score interval of a binomial proportion k / n at z standard normal
// deviates (1.96: 95 %); {0, 1} when n = 0.
std::pair<double, double> wilson_interval(std::size_t k, std::size_t n, double z = 1.959963984540054);

}  // namespace haptic::bench
