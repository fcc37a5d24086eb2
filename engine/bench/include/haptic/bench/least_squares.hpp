#pragma once
// Least-squares slope of y against x over index ranges, the one fit every
// slope metric uses.
#include <cstddef>
#include <span>

namespace haptic::bench {

// Slope of the least-squares line of y over x for indices [begin, end) where
// `exclude` is empty or exclude[i] < 0.5; NaN with fewer than 2 distinct x.
double least_squares_slope(std::span<const double> x, std::span<const double> y, std::size_t begin,
                           std::size_t end, std::span<const double> exclude = {});

// Median of the finite values (NaN when there are none).
double median(std::span<const double> values);

}  // namespace haptic::bench
