#include "haptic/bench/metrics/least_squares.hpp"

#include "haptic/bench/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace haptic::bench {

double least_squares_slope(std::span<const double> x, std::span<const double> y, std::size_t begin,
                           std::size_t end, std::span<const double> exclude) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double n = 0, sx = 0, sy = 0;
  auto used = [&](std::size_t i) {
    return std::isfinite(x[i]) && std::isfinite(y[i]) && (exclude.empty() || exclude[i] < 0.5);
  };
  for (std::size_t i = begin; i < end; ++i)
    if (used(i)) {
      n += 1;
      sx += x[i];
      sy += y[i];
    }
  if (n < 2) return nan;
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = begin; i < end; ++i)
    if (used(i)) {
      sxx += (x[i] - mx) * (x[i] - mx);
      sxy += (x[i] - mx) * (y[i] - my);
    }
  return sxx > 0 ? sxy / sxx : nan;
}

std::vector<double> without_outliers(std::span<const double> x, std::span<const double> y, std::size_t begin,
                                     std::size_t end, std::span<const double> exclude) {
  std::vector<double> out(y.size(), 0.0);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = (!exclude.empty() && exclude[i] >= 0.5) || !std::isfinite(x[i]) || !std::isfinite(y[i]) ? 1.0 : 0.0;
  const double slope = least_squares_slope(x, y, begin, end, out);
  if (!std::isfinite(slope)) return out;
  double sx = 0, sy = 0, n = 0, lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = begin; i < end; ++i)
    if (out[i] < 0.5) {
      sx += x[i], sy += y[i], n += 1;
      lo = std::min(lo, y[i]), hi = std::max(hi, y[i]);
    }
  const double intercept = sy / n - slope * sx / n;
  std::vector<double> absolute;
  for (std::size_t i = begin; i < end; ++i)
    if (out[i] < 0.5) absolute.push_back(std::abs(y[i] - intercept - slope * x[i]));
  // 3 standard deviations of the residuals, from their median absolute value
  // (which a minority of spikes does not inflate), and never below 0.1 % of
  // the range of y (quantized data can have a zero median).
  const double limit = std::max(3.0 * 1.4826 * median(absolute), 1e-3 * (hi - lo));
  for (std::size_t i = begin; i < end; ++i)
    if (out[i] < 0.5 && std::abs(y[i] - intercept - slope * x[i]) > limit) out[i] = 1.0;
  return out;
}

}  // namespace haptic::bench
