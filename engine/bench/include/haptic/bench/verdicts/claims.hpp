#pragma once
// The seed paper's claims checked against a benchmark report. A scene lists
// them under "_claims"; each row names a definition (claim_definitions.hpp),
// the cell (a stabilizer label and a stiffness) and the paper's figure:
//   {"definition": "first_touch_rate_hardness", "stabilizer": "extended_sfa",
//    "stiffness": "5 N/mm" (or "scene"), "near": "5 N/mm", "tolerance": 0.1,
//    "unit": "N/mm", "paper": "5 N/mm"}
//   {"definition": "stable", ...}  {"definition": "cycles_to_converge", "at_most": 10}
//   {"definition": "ranked", "metric": "objects.displayed_stiffness"}
//   {"definition": "only_sfa_displays", "family": ["sfa", "extended_sfa"], "at_least": "3 N/mm"}
// A row may name another "metric" than its definition's (an axis, a
// per-object value) and its own "claim" label.
//
// Two verdicts per row: `agrees` is the scene's own hand (operator sample 0,
// the cell's first seed); `holds` counts the cell's runs (its hands and
// seeds) for which the claim holds on its own.
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/verdicts/claim_definitions.hpp"

namespace haptic::bench {

struct ClaimResult {
  std::string scene, label, paper;
  const ClaimDefinition* definition = nullptr;
  std::string stabilizer;
  double stiffness = std::numeric_limits<double>::quiet_NaN();  // N/m; NaN = the scene's own
  std::string measured;  // the scene's own hand, short
  std::string detail;    // why, in full (a stability reason, the per-wall values)
  bool found = false;    // the cell was in the report
  bool agrees = false;
  // How far the own hand is from holding it: >= 0 holds, larger is better
  // (the margin a search over hands maximizes; -inf without a value).
  double score = -std::numeric_limits<double>::infinity();
  std::size_t row_index = 0;
  std::size_t runs = 0, holds = 0;
  nlohmann::json row;    // the scene's row
};

// Throws Error naming the scene file and the row for a row it cannot read.
std::vector<ClaimResult> check_claims(const std::vector<BenchScene>& scenes, const nlohmann::json& report);

// The same check folded one run at a time, in run order (check_claims() is
// this over the report's runs), for a bench that does not keep its runs.
// Per row it keeps two run records (the cell's first and its own hand) and
// the counts; a §IX row, two flags per hand. An unreadable row throws from
// results(), as check_claims() would.
class ClaimCheck {
 public:
  explicit ClaimCheck(const std::vector<BenchScene>& scenes);
  ~ClaimCheck();
  ClaimCheck(ClaimCheck&&) noexcept;
  ClaimCheck& operator=(ClaimCheck&&) noexcept;

  void add(const nlohmann::json& run);
  std::vector<ClaimResult> results() const;

 private:
  struct RowCheck;
  std::vector<std::unique_ptr<RowCheck>> rows_;
};

// The claim-vs-measurement table, at most 160 columns, with what its columns
// mean and how many of the claims that were run agree ("" when no scene has claims).
std::string claims_table(const std::vector<ClaimResult>& results);

}  // namespace haptic::bench
