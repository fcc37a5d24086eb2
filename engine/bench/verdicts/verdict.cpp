#include "haptic/bench/verdicts/verdict.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace haptic::bench {

std::vector<ContactPhase> contact_phases(const ContactTrace& trace, const std::set<int>& hold_segments,
                                         const PhaseOptions& o) {
  std::vector<ContactPhase> out;
  const std::size_t n = trace.size();
  if (n == 0) return out;
  const auto keep = [&](std::size_t first, std::size_t last) {
    std::size_t c = first;
    while (c < last && trace.touching[c] < 0.5) ++c;
    if (c < last && trace.time_s[last - 1] - trace.time_s[c] >= o.min_length_s - 1e-9)
      out.push_back({trace.time_s[c], trace.time_s[last - 1]});
  };
  if (trace.operator_segment.size() != n) {
    keep(0, n);
    return out;
  }
  for (std::size_t i = 0; i < n;) {
    const bool in = hold_segments.count(trace.operator_segment[i]) > 0;
    std::size_t j = i;
    while (j < n && (hold_segments.count(trace.operator_segment[j]) > 0) == in) ++j;
    if (in) keep(i, j);
    i = j;
  }
  return out;
}

RunVerdict judge_phases(const ContactTrace& trace, const std::vector<ContactPhase>& phases,
                        const std::vector<double>& band_force_N, const std::vector<int>& intent,
                        const StabilityOptions& options) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  RunVerdict out;
  out.peak_to_peak_m = out.peak_to_peak_counts = out.felt_vibration_N = nan;
  if (phases.empty()) {
    out.reason = "no contact phase to judge";
    return out;
  }
  if (!intent.empty() && intent.size() != trace.size())
    throw std::invalid_argument("judge_phases: the operator segments and the trace differ in length");
  if (band_force_N.size() != trace.size())
    throw std::invalid_argument("judge_phases: the band force and the trace differ in length");
  const ContactSignals signals{trace.time_s, trace.penetration_m, trace.touching, band_force_N, intent};
  bool have_reason = false;
  for (const auto& p : phases) {
    StabilityResult r;
    try {
      r = classify_stability(signals, p.begin_s, p.end_s, options);
    } catch (const std::invalid_argument&) {
      continue;  // too short to judge (the lengths were checked above)
    }
    ++out.phases;
    if (!(r.peak_to_peak_m <= out.peak_to_peak_m)) {
      out.peak_to_peak_m = r.peak_to_peak_m;
      out.peak_to_peak_counts = r.peak_to_peak_counts;
    }
    // A phase without a settled contact (NaN) leaves the others' figure alone.
    if (std::isfinite(r.felt_vibration_N) && !(r.felt_vibration_N <= out.felt_vibration_N))
      out.felt_vibration_N = r.felt_vibration_N;
    // NaN (never settled) wins over any time.
    if (std::isnan(r.settling_time_s) || r.settling_time_s > out.settling_time_s)
      if (!std::isnan(out.settling_time_s)) out.settling_time_s = r.settling_time_s;
    out.contact_losses += r.flights.size();
    if ((!r.stable() && out.stable()) || !have_reason) {
      out.kind = r.kind;
      out.growth = r.growth;
      out.reason = r.reason;
      have_reason = true;
    }
  }
  if (out.phases == 0) out.reason = "no contact phase long enough to judge";
  return out;
}

}  // namespace haptic::bench
