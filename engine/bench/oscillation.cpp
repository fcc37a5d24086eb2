#include "haptic/bench/oscillation.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace haptic::bench {

std::vector<HoldWindow> hold_windows(const ContactTrace& trace, const std::set<int>& hold_segments,
                                     const HoldWindowOptions& o) {
  std::vector<HoldWindow> out;
  const std::size_t n = trace.size();
  if (n == 0) return out;
  if (trace.operator_segment.size() == n) {
    std::size_t i = 0;
    while (i < n) {
      const bool in = hold_segments.count(trace.operator_segment[i]) > 0;
      std::size_t j = i;
      while (j < n && (hold_segments.count(trace.operator_segment[j]) > 0) == in) ++j;
      if (in) {
        // From the first contact of the phase, after the impact settles.
        std::size_t c = i;
        while (c < j && trace.touching[c] < 0.5) ++c;
        if (c < j) {
          const double begin = trace.time_s[c] + o.settle_s, end = trace.time_s[j - 1];
          if (end - begin >= o.min_length_s - 1e-9) out.push_back({begin, end});
        }
      }
      i = j;
    }
    return out;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (trace.touching[i] >= 0.5) {
      const double begin = trace.time_s[i] + o.push_settle_s;
      if (trace.time_s.back() - begin >= o.min_length_s) out.push_back({begin, trace.time_s.back()});
      break;
    }
  return out;
}

OscillationResult oscillation(const ContactTrace& trace, const std::vector<HoldWindow>& windows,
                              const StabilityOptions& options) {
  OscillationResult out;
  if (windows.empty()) {
    out.peak_to_peak_m = std::numeric_limits<double>::quiet_NaN();
    out.peak_to_peak_counts = out.peak_to_peak_m;
    out.reason = "no contact hold to judge";
    return out;
  }
  bool have_worst = false;
  for (const auto& w : windows) {
    StabilityResult r;
    try {
      r = classify_stability(trace.time_s, trace.penetration_m, trace.touching, w.begin_s, w.end_s, options);
    } catch (const std::invalid_argument&) {
      continue;  // too short to judge
    }
    ++out.windows;
    const bool unstable = r.verdict == StabilityVerdict::unstable;
    if (r.peak_to_peak_m > out.peak_to_peak_m || std::isnan(out.peak_to_peak_m)) {
      out.peak_to_peak_m = r.peak_to_peak_m;
      out.peak_to_peak_counts = r.peak_to_peak_counts;
    }
    if ((unstable && out.stable) || !have_worst) {
      out.growth = r.growth;
      out.reason = r.reason;
      have_worst = true;
    }
    if (unstable) out.stable = false;
  }
  if (out.windows == 0) out.reason = "no hold window long enough to judge";
  return out;
}

}  // namespace haptic::bench
