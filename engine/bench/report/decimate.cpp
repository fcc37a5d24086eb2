#include "haptic/bench/report/decimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_set>

namespace haptic::bench {
namespace {

int cell(double v, double lo, double hi, int n) {
  if (!(hi > lo)) return 0;
  return std::clamp(static_cast<int>((v - lo) / (hi - lo) * n), 0, n - 1);
}

}  // namespace

std::pair<double, double> finite_range(std::span<const double> v) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const double x : v)
    if (std::isfinite(x)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  return lo <= hi ? std::pair(lo, hi) : std::pair(0.0, 0.0);
}

std::vector<std::size_t> decimate_series(std::span<const double> x, std::span<const double> y, const PixelGrid& g) {
  std::vector<std::size_t> candidates;
  std::size_t i = 0, last_finite = 0;
  const std::size_t n = std::min(x.size(), y.size());
  while (i < n) {
    if (!std::isfinite(y[i])) {
      ++i;
      continue;
    }
    // One pixel column: its lowest and highest finite samples, in time order (the line through them
    // covers the column's pixels).
    const int column = cell(x[i], g.x0, g.x1, g.columns);
    std::size_t lowest = i, highest = i;
    for (; i < n && cell(x[i], g.x0, g.x1, g.columns) == column; ++i) {
      if (!std::isfinite(y[i])) continue;
      last_finite = i;
      if (y[i] < y[lowest]) lowest = i;
      if (y[i] > y[highest]) highest = i;
    }
    std::size_t picked[] = {std::min(lowest, highest), std::max(lowest, highest)};
    for (const std::size_t p : picked)
      if (candidates.empty() || candidates.back() != p) candidates.push_back(p);
  }
  // The series ends where its last finite sample is, not at its last column's extreme.
  if (!candidates.empty() && last_finite != candidates.back()) candidates.push_back(last_finite);
  // Drop a point on the pixel of the one kept before it, and the inside of a flat run: the line drawn
  // through what is left covers the same pixels.
  std::vector<std::size_t> out;
  const auto row = [&](std::size_t k) { return cell(y[k], g.y0, g.y1, g.rows); };
  const auto column = [&](std::size_t k) { return cell(x[k], g.x0, g.x1, g.columns); };
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const std::size_t c = candidates[k];
    const bool has_next = k + 1 < candidates.size();
    if (!out.empty() && has_next) {
      const std::size_t p = out.back();
      if (row(p) == row(c) && row(candidates[k + 1]) == row(c)) continue;
      if (row(p) == row(c) && column(p) == column(c)) continue;
    }
    out.push_back(c);
  }
  return out;
}

std::vector<std::size_t> decimate_path(std::span<const double> x, std::span<const double> y, const PixelGrid& g) {
  std::vector<std::size_t> out;
  const std::size_t n = std::min(x.size(), y.size());
  // The pen is at the last point kept. A step to another pixel is kept unless the line between those two
  // pixels is drawn already: a path that dithers between neighbouring pixels (an encoder count, a noisy
  // force) draws nothing new, and keeping it would cost a point per sample.
  std::unordered_set<std::uint64_t> drawn;
  const auto key = [&](int a, int b) {
    return static_cast<std::uint64_t>(std::min(a, b)) << 32 | static_cast<std::uint32_t>(std::max(a, b));
  };
  int pen = -1;
  bool broken = true;
  std::size_t last_seen = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      if (!broken) {
        if (out.back() != last_seen) out.push_back(last_seen);  // where the path was before the break
        out.push_back(i);
      }
      broken = true;
      continue;
    }
    const int here = cell(y[i], g.y0, g.y1, g.rows) * g.columns + cell(x[i], g.x0, g.x1, g.columns);
    last_seen = i;
    if (broken) {
      out.push_back(i);
      pen = here;
      broken = false;
      continue;
    }
    if (here == pen || !drawn.insert(key(pen, here)).second) continue;
    out.push_back(i);
    pen = here;
  }
  if (!broken && !out.empty() && out.back() != last_seen) out.push_back(last_seen);
  return out;
}

}  // namespace haptic::bench
