#include "haptic/bench/metrics/rate_hardness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "haptic/bench/metrics/least_squares.hpp"

namespace haptic::bench {

std::vector<ContactOnset> contact_onsets(const ContactTrace& trace, std::span<const ContactEpisode> episodes,
                                         std::span<const PressingPath> paths, const RateHardnessOptions& o) {
  std::vector<ContactOnset> out;
  const auto window_ticks = static_cast<std::size_t>(std::llround(o.window_s / trace.period_s));
  for (std::size_t k = 0; k < episodes.size(); ++k) {
    const ContactEpisode& ep = episodes[k];
    if (!ep.from_free_space) continue;
    std::size_t end = std::min(ep.end, ep.begin + window_ticks);
    // Only the first pressing path: the law may change when it ends (extended SFA).
    for (const auto& p : paths)
      if (p.episode == k) {
        end = std::min(end, p.end + 1);
        break;
      }
    if (end - ep.begin < o.min_samples) continue;
    // Both slopes without the force's outliers: a passivity controller's
    // spike cannot double it, a clean onset keeps every sample.
    // On the window's samples alone (its mask is its size, not the trace's).
    const std::size_t n = end - ep.begin;
    const auto window = [&](const std::vector<double>& v) {
      return v.empty() ? std::span<const double>() : std::span<const double>(v).subspan(ep.begin, n);
    };
    const auto time = window(trace.time_s), force = window(trace.force_N);
    const auto mask = without_outliers(time, force, 0, n, window(trace.saturated));
    const double fdot = least_squares_slope(time, force, 0, n, mask);
    const double edot = least_squares_slope(time, window(trace.penetration_m), 0, n, mask);
    if (!(edot > 0) || !std::isfinite(fdot)) continue;
    // The rise is meaningful only when the force's scatter about its line
    // (rms, the outliers included) stays below a quarter of the rise over
    // the window: otherwise the onset is the controller's noise.
    double sst = 0;
    std::size_t used = 0;
    const double tm = 0.5 * (trace.time_s[ep.begin] + trace.time_s[end - 1]);
    double fm = 0;
    for (std::size_t i = ep.begin; i < end; ++i)
      if (trace.saturated[i] < 0.5) fm += trace.force_N[i], ++used;
    fm /= static_cast<double>(std::max<std::size_t>(used, 1));
    for (std::size_t i = ep.begin; i < end; ++i)
      if (trace.saturated[i] < 0.5) sst += std::pow(trace.force_N[i] - fm - fdot * (trace.time_s[i] - tm), 2);
    const double scatter = std::sqrt(sst / static_cast<double>(std::max<std::size_t>(used, 1)));
    const double rise = std::abs(fdot) * (trace.time_s[end - 1] - trace.time_s[ep.begin]);
    out.push_back({k, ep.begin, end, ep.object, fdot / edot, edot, scatter > 0.25 * rise});
  }
  return out;
}

double rate_hardness(std::span<const ContactOnset> onsets, int object) {
  double sum = 0;
  int n = 0;
  for (const auto& o : onsets)
    if ((object < 0 || o.object == object) && !o.noisy) {
      sum += o.rate_hardness_N_per_m;
      ++n;
    }
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

namespace {
// The index of the run's first contact (with `object` when >= 0), or -1.
long first_episode(std::span<const ContactEpisode> episodes, int object) {
  for (std::size_t k = 0; k < episodes.size(); ++k)
    if (object < 0 || episodes[k].object == object) return static_cast<long>(k);
  return -1;
}
}  // namespace

double first_touch_rate_hardness(std::span<const ContactOnset> onsets, std::span<const ContactEpisode> episodes,
                                 int object) {
  const long first = first_episode(episodes, object);
  for (const auto& o : onsets)
    if (static_cast<long>(o.episode) == first && !o.noisy) return o.rate_hardness_N_per_m;
  return std::numeric_limits<double>::quiet_NaN();
}

double recontact_rate_hardness(std::span<const ContactOnset> onsets, std::span<const ContactEpisode> episodes) {
  const long first = first_episode(episodes, -1);
  double sum = 0;
  int n = 0;
  for (const auto& o : onsets)
    if (static_cast<long>(o.episode) != first && !o.noisy) {
      sum += o.rate_hardness_N_per_m;
      ++n;
    }
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> rate_hardness_series(const ContactTrace& trace, std::span<const PressingPath> paths,
                                         double window_s) {
  std::vector<double> out(trace.size(), std::numeric_limits<double>::quiet_NaN());
  const auto w = static_cast<std::size_t>(std::llround(window_s / trace.period_s));
  const double min_move = trace.encoder_step_m > 0 ? 3.0 * trace.encoder_step_m : 30e-6;
  for (const auto& p : paths)
    for (std::size_t i = p.begin + 1; i <= p.end; ++i) {
      const std::size_t lo = i > p.begin + w ? i - w : p.begin;
      if (trace.penetration_m[i] - trace.penetration_m[lo] < min_move) continue;
      out[i] = least_squares_slope(trace.penetration_m, trace.force_N, lo, i + 1, trace.saturated);
    }
  return out;
}

}  // namespace haptic::bench
