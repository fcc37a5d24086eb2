#include "haptic/bench/metrics/pressing_paths.hpp"

#include <cmath>

namespace haptic::bench {

std::vector<ContactEpisode> contact_episodes(const ContactTrace& trace) {
  std::vector<ContactEpisode> out;
  const std::size_t n = trace.size();
  std::size_t i = 0;
  while (i < n) {
    if (trace.touching[i] < 0.5) {
      ++i;
      continue;
    }
    ContactEpisode ep;
    ep.begin = i;
    ep.object = trace.object.empty() ? -1 : trace.object[i];
    ep.from_free_space = i > 0;
    while (i < n && trace.touching[i] >= 0.5) ++i;
    ep.end = i;
    ep.exits = i < n;
    out.push_back(ep);
  }
  return out;
}

double default_path_hysteresis(const ContactTrace& trace) {
  return trace.encoder_step_m > 0.0 ? 2.0 * trace.encoder_step_m : 10e-6;
}

std::vector<PressingPath> pressing_paths(const ContactTrace& trace, std::span<const ContactEpisode> episodes,
                                         double hysteresis_m) {
  std::vector<PressingPath> out;
  const auto& e = trace.penetration_m;
  for (std::size_t k = 0; k < episodes.size(); ++k) {
    const ContactEpisode& ep = episodes[k];
    if (ep.end <= ep.begin) continue;
    // Start pressing (contact from outside begins with e rising).
    bool pressing = true;
    std::size_t lo = ep.begin, hi = ep.begin;  // indices of the running min / max
    for (std::size_t i = ep.begin; i < ep.end; ++i) {
      if (std::isnan(e[i])) continue;
      if (pressing) {
        if (e[i] > e[hi]) hi = i;
        if (e[i] < e[hi] - hysteresis_m) {
          out.push_back({lo, hi, k, trace.object.empty() ? -1 : trace.object[lo]});
          pressing = false;
          lo = i;
        }
      } else {
        if (e[i] < e[lo]) lo = i;
        if (e[i] > e[lo] + hysteresis_m) {
          pressing = true;
          hi = i;
        }
      }
    }
    // A path still pressing when the episode ends (the trace ends, or the
    // contact broke while pressing) ends at its deepest sample.
    if (pressing && hi > lo) out.push_back({lo, hi, k, trace.object.empty() ? -1 : trace.object[lo]});
  }
  return out;
}

}  // namespace haptic::bench
