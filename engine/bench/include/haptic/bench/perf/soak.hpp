#pragma once
// A soak: a scene run for the equivalent of hours of servo ticks in fast
// mode, a randomized hand per segment (the scene's operator population,
// docs/operators.md) and stabilizer swaps every few seconds, checking on the
// way that the resident memory does not grow, that the simulated device's
// energy balance holds to rounding, that no tick allocates and that no swap
// steps the force by more than its blend allows.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "haptic/bench/runner/bench_runner.hpp"

namespace haptic::bench {

struct SoakOptions {
  double simulated_s = 86400.0;         // 24 h of servo ticks
  double swap_every_s = 5.0;            // a stabilizer swap this often
  std::vector<std::string> stabilizers;  // labels cycled by the swaps (empty: the scene's _bench list)
  int operators = 20;                   // population samples, one per segment in turn
  double memory_every_s = 600.0;        // simulated time between resident-size samples
};

struct SoakReport {
  std::size_t ticks = 0, segments = 0, swaps = 0;
  double simulated_s = 0, wall_s = 0;
  // Resident set size, MiB: after the first segment (warm), the largest, the last.
  double rss_warm_MiB = 0, rss_max_MiB = 0, rss_end_MiB = 0;
  // Largest |kinetic - kinetic(0) - (actuator + operator - damping - friction
  // - end stop)| of a segment, J, and the largest energy term it is of.
  double energy_residual_J = 0, energy_scale_J = 0;
  std::size_t tick_allocations = 0;
  // Largest force step between ticks within swap blends, N, and its bound:
  // the largest step outside blends plus the blend's own 2 F_peak T/t_blend.
  double swap_step_N = 0, swap_step_bound_N = 0;
  std::string stop_reason;  // "" when every tick ran
  // Which checks failed, one line each ("" when all held).
  std::string failures() const;
};

// Resident set size of this process, MiB (/proc/self/statm; 0 elsewhere).
double resident_MiB();

// `allocations` returns the process's allocation count (a counting
// operator new); `progress` gets the simulated fraction done.
SoakReport run_soak(const BenchScene& scene, PluginRegistry& registry, const SoakOptions& options,
                    const std::function<std::size_t()>& allocations,
                    const std::function<void(double)>& progress = {});

}  // namespace haptic::bench
