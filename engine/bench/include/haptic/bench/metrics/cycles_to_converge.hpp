#pragma once
// How many in-contact interaction cycles the displayed stiffness takes to
// settle within a tolerance of the desired stiffness (seed Fig. 6c: "within
// a few in-contact interaction cycles").
#include <optional>
#include <span>

#include "haptic/bench/metrics/displayed_stiffness.hpp"

namespace haptic::bench {

struct ConvergenceOptions {
  double tolerance = 0.10;  // |k_d - k_de| <= tolerance * k_de
  std::size_t smoothing = 3;  // centred running median over this many paths (odd; 1 = raw)
};

// The 1-based index, among the qualifying pressing paths of `object` (all
// when < 0), of the first path from which on the running-median k_d stays
// within tolerance of `desired_N_per_m` until the last path; nullopt when
// the last one is outside (it never converged) or there are no paths.
std::optional<int> cycles_to_converge(std::span<const PathStiffness> paths, double desired_N_per_m,
                                      int object = -1, const ConvergenceOptions& options = {});

}  // namespace haptic::bench
