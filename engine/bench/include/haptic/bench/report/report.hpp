#pragma once
// The benchmark report: {"bench": {...matrix...}, "runs": [...]} (SI units),
// merging shard reports into the report a single run gives, and the
// side-by-side terminal table (N/mm and mm for people).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/runner/run_matrix.hpp"

namespace haptic::bench {

// `shard` is recorded only for a slice (merge removes it).
nlohmann::json make_report(const std::vector<SceneMatrix>& matrix, std::size_t runs_total,
                           std::vector<nlohmann::json> runs, std::optional<Shard> shard = std::nullopt);
// The report but its runs ("runs": []), from its cells (cell_statistics.hpp):
// what a bench that spools its runs (run_spool.hpp) writes around them.
nlohmann::json report_head(const std::vector<SceneMatrix>& matrix, std::size_t runs_total, nlohmann::json cells,
                           std::optional<Shard> shard = std::nullopt);

// Combines slices of one matrix (slice_merge.hpp). Throws Error naming the
// file (`files[i]`, else "input i") when the slices come from different
// matrices, a run appears twice, or runs are missing.
nlohmann::json merge_reports(const std::vector<nlohmann::json>& reports, const std::vector<std::string>& files = {});

// One table per scene: a row per stiffness and stabilizer (seeds combined:
// "stable" as stable/total, the numbers as medians); report_table.hpp folds
// it one run at a time.
std::string report_table(const nlohmann::json& report);

// Reads a JSON file (throws Error naming the file).
nlohmann::json read_json_file(const std::string& path);

}  // namespace haptic::bench
