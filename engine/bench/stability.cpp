#include "haptic/bench/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace haptic::bench {

const char* to_string(StabilityVerdict verdict) {
  return verdict == StabilityVerdict::stable ? "stable" : "unstable";
}

namespace {

// Peak-to-peak of the residual after removing the line through the means of
// the block's two halves (unbiased for a ramp, and, unlike a least-squares
// line, not tilted by an oscillation that fills each half).
double detrended_peak_to_peak(std::span<const double> t, std::span<const double> y, std::size_t begin,
                              std::size_t end) {
  const std::size_t mid = begin + (end - begin) / 2;
  const auto mean = [&](std::span<const double> v, std::size_t a, std::size_t b) {
    double s = 0;
    for (std::size_t i = a; i < b; ++i) s += v[i];
    return s / static_cast<double>(b - a);
  };
  const double t1 = mean(t, begin, mid), y1 = mean(y, begin, mid);
  const double t2 = mean(t, mid, end), y2 = mean(y, mid, end);
  const double slope = t2 > t1 ? (y2 - y1) / (t2 - t1) : 0.0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = begin; i < end; ++i) {
    const double r = y[i] - y1 - slope * (t[i] - t1);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  return hi - lo;
}

}  // namespace

double first_contact_time(std::span<const double> time_s, std::span<const double> in_contact) {
  for (std::size_t i = 0; i < std::min(time_s.size(), in_contact.size()); ++i)
    if (in_contact[i] >= 0.5) return time_s[i];
  return std::numeric_limits<double>::infinity();
}

StabilityResult classify_stability(std::span<const double> time_s, std::span<const double> position_m,
                                   std::span<const double> in_contact, double t_begin_s, double t_end_s,
                                   const StabilityOptions& o) {
  if (time_s.size() != position_m.size() || (!in_contact.empty() && in_contact.size() != time_s.size()))
    throw std::invalid_argument("classify_stability: time, position and contact series differ in length");
  // The window's samples.
  std::size_t begin = 0, end = time_s.size();
  while (begin < end && time_s[begin] < t_begin_s) ++begin;
  while (end > begin && time_s[end - 1] > t_end_s) --end;
  if (end - begin < 6)
    throw std::invalid_argument("classify_stability: the window holds fewer than 6 samples");

  StabilityResult r;
  if (!in_contact.empty())
    for (std::size_t i = begin; i < end; ++i)
      if (in_contact[i] < 0.5) ++r.samples_out_of_contact;
  r.lost_contact = r.samples_out_of_contact > 0;

  const double span_s = time_s[end - 1] - time_s[begin];
  const double block = std::min(o.block_s, span_s / 3.0);
  std::vector<double> env;
  std::size_t i = begin;
  const double t0 = time_s[begin];
  for (std::size_t k = 0;; ++k) {
    const double lo = t0 + static_cast<double>(k) * block, hi = lo + block;
    if (hi > time_s[end - 1] + 1e-12 * std::abs(hi)) break;
    std::size_t j = i;
    while (j < end && time_s[j] < hi) ++j;
    if (j - i >= 3) env.push_back(detrended_peak_to_peak(time_s, position_m, i, j));
    i = j;
  }
  if (env.size() < 3) throw std::invalid_argument("classify_stability: fewer than 3 blocks of 3 samples");
  r.blocks = env.size();
  const std::size_t third = std::max<std::size_t>(1, env.size() / 3);
  double first = 0, last = 0, peak = 0;
  for (std::size_t k = 0; k < third; ++k) first += env[k];
  for (std::size_t k = env.size() - third; k < env.size(); ++k) {
    last += env[k];
    peak = std::max(peak, env[k]);
  }
  r.first_envelope_m = first / static_cast<double>(third);
  r.last_envelope_m = last / static_cast<double>(third);
  r.peak_to_peak_m = peak;
  const double q = o.encoder_step_m;
  r.peak_to_peak_counts = q > 0 ? peak / q : 0.0;
  const double floor = std::max(o.noise_floor_counts * q, o.noise_floor_m);
  r.growth = std::max(r.last_envelope_m, floor) / std::max(r.first_envelope_m, floor);
  const double limit = std::max(o.max_peak_to_peak_counts * q, o.min_peak_to_peak_m);

  std::ostringstream why;
  why.precision(3);
  const bool sustained = peak > limit && r.growth >= 1.0 / o.growth_limit;
  const bool growing = r.growth > o.growth_limit && r.last_envelope_m > 2.0 * floor;
  if (r.lost_contact) {
    why << "lost contact on " << r.samples_out_of_contact << " samples of the hold window";
  } else if (growing) {
    why << "growing oscillation: envelope ratio " << r.growth << " > " << o.growth_limit
        << ", peak-to-peak " << peak * 1e3 << " mm";
  } else if (sustained) {
    why << "sustained oscillation: peak-to-peak " << peak * 1e3 << " mm > limit " << limit * 1e3
        << " mm, envelope ratio " << r.growth;
  } else {
    why << "peak-to-peak " << peak * 1e3 << " mm (limit " << limit * 1e3 << " mm), envelope ratio "
        << r.growth;
  }
  r.verdict = (r.lost_contact || sustained || growing) ? StabilityVerdict::unstable : StabilityVerdict::stable;
  r.reason = why.str();
  return r;
}

}  // namespace haptic::bench
