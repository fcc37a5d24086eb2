#pragma once
// Rate-hardness (Lawrence et al. 2000; seed eq. 6): the initial rate of
// change of force over the penetration velocity when contact is made from
// free space. An ideal spring K gives K.
#include <span>
#include <vector>

#include "haptic/bench/metrics/contact_trace.hpp"
#include "haptic/bench/metrics/pressing_paths.hpp"

namespace haptic::bench {

struct RateHardnessOptions {
  double window_s = 0.02;  // from the first contact sample, cut at the end of the first pressing path
  std::size_t min_samples = 4;
};

struct ContactOnset {
  std::size_t episode = 0;
  std::size_t begin = 0, end = 0;  // window [begin, end)
  int object = -1;
  double rate_hardness_N_per_m = 0;  // (df/dt) / (de/dt), least-squares slopes over the window without the force's outliers
  double velocity_m_per_s = 0;       // de/dt over the window
  // The force's rms scatter about its line exceeds a quarter of its rise
  // over the window: noise (a passivity controller's), not a rise; not used.
  bool noisy = false;
};

// One entry per episode that starts from free space with a usable window
// (enough samples, de/dt > 0).
std::vector<ContactOnset> contact_onsets(const ContactTrace& trace, std::span<const ContactEpisode> episodes,
                                         std::span<const PressingPath> paths,
                                         const RateHardnessOptions& options = {});

// Mean rate-hardness over the onsets that are not noisy (of `object` when >= 0); NaN when none.
double rate_hardness(std::span<const ContactOnset> onsets, int object = -1);

// Seed eq. 6 as the seed defines it: the rate-hardness of the first pressing
// path after contact, at the run's first contact (with `object` when >= 0).
// NaN when that contact has no usable onset (not from free space, too
// short, or noisy).
double first_touch_rate_hardness(std::span<const ContactOnset> onsets, std::span<const ContactEpisode> episodes,
                                 int object = -1);
// Mean rate-hardness of the onsets of every later contact (bounces and new
// touches), reported apart from the first touch; NaN when there are none.
double recontact_rate_hardness(std::span<const ContactOnset> onsets, std::span<const ContactEpisode> episodes);

// Running rate-hardness for plots: on pressing-path ticks, the least-squares
// df/de over the path's last `window_s` (from the path start when shorter),
// once e moved at least three encoder counts there; NaN elsewhere.
std::vector<double> rate_hardness_series(const ContactTrace& trace, std::span<const PressingPath> paths,
                                         double window_s = 0.1);

}  // namespace haptic::bench
