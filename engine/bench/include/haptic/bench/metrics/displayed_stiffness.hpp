#pragma once
// Displayed stiffness k_d (seed §III): force over penetration from the
// original boundary, f1/(x0 - x2), at the deepest point of each pressing
// path (the secant, of the kinesthetic parts of force and penetration: both
// low-passed at kinesthetic_Hz with zero phase, so that the chatter the hand
// feels as vibration does not count as stiffness), beside the least-squares slope of
// force over penetration along the same path. Saturated samples are excluded.
#include <cstddef>
#include <span>
#include <vector>

#include "haptic/bench/metrics/contact_trace.hpp"
#include "haptic/bench/metrics/felt_vibration.hpp"
#include "haptic/bench/metrics/pressing_paths.hpp"

namespace haptic::bench {

struct PathStiffness {
  std::size_t path = 0;       // index into the paths given
  std::size_t end = 0;        // tick of the deepest sample
  int object = -1;
  double secant_N_per_m = 0;  // kinesthetic f / e at the deepest sample
  double slope_N_per_m = 0;   // least-squares df/de over the path (NaN if < 2 distinct e)
  // Components along the world axes: f_a / (e * n_a), NaN where |n_a| < 0.3.
  double axis_N_per_m[3] = {0, 0, 0};
};

struct DisplayedStiffnessOptions {
  // Paths whose deepest penetration is below this are skipped (the secant
  // of a penetration of one or two counts is mostly quantization);
  // 0 = 2 encoder counts (or 20 µm without quantization).
  double min_depth_m = 0.0;
  std::size_t summary_paths = 5;  // the summary is the median of the last N qualifying paths
  double kinesthetic_Hz = FeltVibrationOptions{}.low_Hz;  // the force/vibration boundary
};

// One entry per qualifying pressing path (deep enough, deepest sample not saturated).
std::vector<PathStiffness> path_stiffness(const ContactTrace& trace, std::span<const PressingPath> paths,
                                          const DisplayedStiffnessOptions& options = {});

// Median secant of the last `summary_paths` entries (of `object` when >= 0); NaN when none.
double displayed_stiffness(std::span<const PathStiffness> paths, int object = -1,
                           std::size_t summary_paths = 5);
// The same for the least-squares slope.
double displayed_stiffness_slope(std::span<const PathStiffness> paths, int object = -1,
                                 std::size_t summary_paths = 5);
// Median over the last paths of one axis component (0 = x, 1 = y, 2 = z).
double displayed_stiffness_axis(std::span<const PathStiffness> paths, int axis, std::size_t summary_paths = 5);

}  // namespace haptic::bench
