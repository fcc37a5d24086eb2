#pragma once
// Slopes of y against x over index ranges (least squares, and a robust
// refit without outliers), the fits every slope metric uses.
#include <cstddef>
#include <span>
#include <vector>


namespace haptic::bench {

// Slope of the least-squares line of y over x for indices [begin, end) where
// `exclude` is empty or exclude[i] < 0.5; NaN with fewer than 2 distinct x.
double least_squares_slope(std::span<const double> x, std::span<const double> y, std::size_t begin,
                           std::size_t end, std::span<const double> exclude = {});

// An exclusion mask (1 = left out; the size of y) that adds to `exclude` the
// samples of [begin, end) whose residual from the least-squares line exceeds
// 3 standard deviations estimated from the median absolute residual: a
// minority of spikes (a passivity controller's) is dropped, a clean line
// keeps every sample. Fit the slopes of interest with it.
std::vector<double> without_outliers(std::span<const double> x, std::span<const double> y, std::size_t begin,
                                     std::size_t end, std::span<const double> exclude = {});


}  // namespace haptic::bench
