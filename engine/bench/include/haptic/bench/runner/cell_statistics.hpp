#pragma once
// Per-cell statistics of a benchmark report: one cell per scene x
// stabilizer x stiffness, over its operator samples and seeds (docs/metrics.md,
// "Cells").
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/statistics.hpp"

namespace haptic::bench {

// {"median", "iqr": [q1, q3]} of the finite values (nulls when none);
// quartiles by linear interpolation between order statistics.
nlohmann::json median_iqr(std::vector<double> values);

// The cells of a report's runs, in run order of first appearance:
// scene, stabilizer, desired_stiffness (null: the scene's own), operators
// (runs with a verdict), stable_fraction, stable_fraction_ci95, failing
// (operator samples and seeds of the unstable runs), instabilities (count
// per kind), and median/IQR of displayed_stiffness, rate_hardness,
// felt_vibration and energy_generated. Runs with an error are counted in
// "errors" and left out of the rest.
nlohmann::json cells(const nlohmann::json& runs);

// The same cells folded one run at a time (cells() is this over every run),
// for a bench that does not keep its runs: per cell its counts, the failing
// runs' (sample, seed, kind), and per run only the four doubles whose exact
// medians and quartiles need every value (32 bytes a run).
class CellStatistics {
 public:
  void add(const nlohmann::json& run);
  nlohmann::json to_json() const;

 private:
  struct Failing {
    int operator_sample;
    nlohmann::json seed;
    std::string instability;
  };
  struct Cell {
    std::string scene, stabilizer;
    nlohmann::json desired_stiffness;
    bool from_scene = false;
    std::size_t n = 0, stable = 0, errors = 0;
    std::vector<Failing> failing;
    std::map<std::string, std::size_t> kinds;
    std::vector<double> kd, hr, vib, energy;
  };
  std::vector<Cell> cells_;  // in order of first appearance
  std::map<std::string, std::size_t> index_;
};

}  // namespace haptic::bench
