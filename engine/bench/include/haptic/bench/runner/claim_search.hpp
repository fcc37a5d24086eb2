#pragma once
// Where each claim holds: a search over the operator's parameters. The
// space is the scene's data, its "_search" section:
//   {"points": 64, "overrides": ["duration=20 s"], "parameters": [
//     {"name": "landing speed", "paths": ["operator.script.0.speed"], "unit": "m/s",
//      "range": ["20 mm/s", "300 mm/s"], "log": true},
//     {"name": "cycles", "paths": ["operator.script.3.count"], "range": [1, 20], "integer": true}, ...]}
// Points are spread as a Latin hypercube drawn from the scene's seed (every
// parameter's range covered evenly; deterministic). At each point the scene's hand is the point's, and each
// claim's cell runs with it; a claim holds at a point when its own-hand
// verdict does. Per claim: the share of the space where it holds, the
// range of each parameter over the points that hold, the two parameters
// its margin follows most (Spearman's rank correlation), and the most
// favourable point.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/verdicts/claims.hpp"

namespace haptic::bench {

struct SearchParameter {
  std::string name;
  std::vector<std::string> paths;  // scene paths set to the value (--set syntax)
  std::string unit;                // the value's SI unit ("" = a number)
  double lo = 0, hi = 0;           // SI
  bool log = false, integer = false;
  double at(double u) const;       // the value at u in [0, 1)
};

struct SearchSpace {
  std::vector<SearchParameter> parameters;
  int points = 64;
  std::vector<std::string> overrides;  // applied at every point ("duration=20 s")
};

// The scene's "_search" section; throws Error naming the file and key.
SearchSpace search_space(const BenchScene& scene);

struct ClaimRegion {
  ClaimResult claim;                   // at the scene's own hand (the base bench)
  std::size_t points = 0, holding = 0;
  std::vector<std::vector<double>> values;  // per point, per parameter (SI)
  std::vector<double> score;           // per point: the claim's margin (>= 0 holds)
  std::vector<bool> holds;             // per point
  std::vector<double> region_lo, region_hi;  // per parameter over the holding points (SI; NaN: none)
  std::vector<double> correlation;     // per parameter: Spearman's rho of value and margin
  int strongest = -1, second = -1;     // the two parameters the margin follows most
  int favourable = -1;                 // the point of the largest margin
};

struct SearchOptions {
  int points = 0;  // 0 = the scene's
  int jobs = 1;
  bool progress = false;
  std::vector<std::string> overrides;
};

// Every claim of `scene` over the space. Throws what the bench throws.
std::vector<ClaimRegion> search_claims(const BenchScene& scene, const std::filesystem::path& file,
                                       PluginRegistry& registry, const SearchOptions& options);

// "holds at 12 of 64 points (19 % [11-30]): landing speed 20-60 mm/s, ...; most
// favourable: ...", one paragraph per claim, SI converted to the parameters' units.
std::string region_text(const ClaimRegion& region, const SearchSpace& space);

// {"claims": [{"label", "definition", "points", "holding", "region": {name: [lo, hi]}, "favourable": {name: v},
//   "strongest": [name, name], "correlation": {name: rho}}]} in SI.
nlohmann::json regions_json(const std::vector<ClaimRegion>& regions, const SearchSpace& space);

// The scene of the most favourable point of each claim that holds somewhere:
// the point's overrides applied, its "_claims" that one row and its "_bench"
// that row's cell. Written as DIR/<scene>_<row>.json; returns the files.
std::vector<std::filesystem::path> write_favourable_scenes(const std::vector<ClaimRegion>& regions,
                                                           const BenchScene& scene, const std::filesystem::path& file,
                                                           const SearchSpace& space, const std::filesystem::path& dir);

// A scatter map per claim over its two strongest parameters (PNG), holding
// points filled; returns the files.
std::vector<std::filesystem::path> draw_region_maps(const std::vector<ClaimRegion>& regions, const SearchSpace& space,
                                                    const std::filesystem::path& dir);

}  // namespace haptic::bench
