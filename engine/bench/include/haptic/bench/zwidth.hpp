#pragma once
// Z-width (Colgate & Brown 1994), automated: for each device profile,
// stabilizer and virtual damping B, the largest wall stiffness K rendered
// stably for every one of a set of randomized operators, found by bisection
// in log K. The stable (K, B) region is the set below K_max(B).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/registry.hpp"

namespace haptic::bench {

struct ZWidthOptions {
  std::vector<std::string> stabilizers;  // labels (settings may map them to plugins)
  std::vector<std::string> devices;      // profiles; empty = the scene's
  std::vector<double> damping{0.0};      // virtual damping B of every object, N*s/m
  int operators = 3;                     // randomized operators per K
  double k_min_N_per_m = 100.0, k_max_N_per_m = 50000.0;
  int steps = 8;                         // bisection steps in log K (ratio (k_max/k_min)^(1/2^steps))
  double operator_spread = 1.5;          // hand mass, grip stiffness and damping scaled by [1/s, s]
  double duration_s = 0;                 // 0 = the scene's
  std::vector<std::string> overrides;
  nlohmann::json settings = nlohmann::json::object();
  int jobs = 1;
  bool progress = false;
};

struct ZWidthCell {
  std::string device, stabilizer;
  double damping_N_s_per_m = 0;
  double k_stable_N_per_m = 0;    // largest K found stable (NaN when even k_min is not)
  double k_unstable_N_per_m = 0;  // smallest K found unstable (NaN when even k_max is stable)
  double passivity_bound_N_per_m = 0;  // Colgate: 2 (b_m - |B|) / T (0 when b_m unknown)
  int runs = 0;
  std::string note;  // why the first unstable K was unstable
};

// The operator of randomized operator `index` (0 = the scene's own): the
// hand's mass, grip stiffness and grip damping scaled by factors drawn
// log-uniformly in [1/spread, spread] from `index` (deterministic).
nlohmann::json randomized_operator(const nlohmann::json& spec, int index, double spread);

std::vector<ZWidthCell> zwidth(const std::filesystem::path& scene, PluginRegistry& registry,
                               const ZWidthOptions& options);

nlohmann::json zwidth_json(const std::vector<ZWidthCell>& cells, const ZWidthOptions& options);
std::string zwidth_table(const std::vector<ZWidthCell>& cells);
// K_max against B per device (one line per stabilizer), PNG and SVG.
std::vector<std::filesystem::path> zwidth_plots(const std::vector<ZWidthCell>& cells,
                                                const std::filesystem::path& dir);

}  // namespace haptic::bench
