#pragma once
// Contact episodes and pressing/releasing paths (seed §II: the motion into
// the VE is a pressing path, the motion back a releasing path; one of each
// is an interaction cycle).
#include <cstddef>
#include <span>
#include <vector>

#include "haptic/bench/metrics/contact_trace.hpp"

namespace haptic::bench {

// A maximal run of touching ticks [begin, end).
struct ContactEpisode {
  std::size_t begin = 0, end = 0;
  int object = -1;          // object at the first tick
  bool from_free_space = true;  // false when the trace starts in contact
  bool exits = false;           // false when the trace ends in contact
};

std::vector<ContactEpisode> contact_episodes(const ContactTrace& trace);

// A pressing path [begin, end]: e rises from its start to its deepest sample
// `end` (inclusive).
struct PressingPath {
  std::size_t begin = 0, end = 0;
  std::size_t episode = 0;  // index into contact_episodes()
  int object = -1;
};

// Pressing paths inside each episode. The direction switches only after a
// reversal of more than `hysteresis_m` from the last extreme (quantization
// would otherwise split a path at every repeated encoder count); a path runs
// from a minimum to the next maximum of e.
std::vector<PressingPath> pressing_paths(const ContactTrace& trace, std::span<const ContactEpisode> episodes,
                                         double hysteresis_m);

// The default hysteresis: two encoder counts, or 10 µm without quantization.
double default_path_hysteresis(const ContactTrace& trace);

}  // namespace haptic::bench
