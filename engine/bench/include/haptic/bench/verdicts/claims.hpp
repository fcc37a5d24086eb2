#pragma once
// Claims of a paper checked against a benchmark report. A scene lists them
// under "_claims"; each names the cell (stabilizer, stiffness) and a test:
//   {"claim": "text", "paper": "what the paper reports",
//    "stabilizer": "sfa", "stiffness": "10 N/mm" (or "scene"),
//    "metric": "stable", "expect": true}
//   {"metric": "rate_hardness", "near": "0.8 N/mm", "tolerance": 0.15, "unit": "N/mm"}
//   {"metric": "cycles_to_converge", "at_most": 10}
//   {"metric": "boundary_shift", "between": ["0.3 mm", "2 mm"], "unit": "mm"}
//   {"metric": "objects.rate_hardness", "ranked": true}   (per-object values in the
//     order of the objects' desired stiffness)
// Seeds and operator samples of a cell are combined: stable = every run;
// numbers = the median; "holds for" = the share of runs for which the claim
// holds on its own (with a 95 % Wilson interval).
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/runner/bench_runner.hpp"

namespace haptic::bench {

struct ClaimResult {
  std::string scene, claim, paper, measured;
  bool agrees = false;
  bool found = false;  // the cell was in the report
  std::size_t runs = 0, holds = 0;  // the cell's runs, and those for which the claim holds on its own
};

std::vector<ClaimResult> check_claims(const std::vector<BenchScene>& scenes, const nlohmann::json& report);

// The claim-vs-measurement table ("" when no scene has claims).
std::string claims_table(const std::vector<BenchScene>& scenes, const nlohmann::json& report);

}  // namespace haptic::bench
