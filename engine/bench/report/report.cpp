#include "haptic/bench/statistics.hpp"
#include "haptic/bench/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include "haptic/bench/runner/cell_statistics.hpp"
#include "haptic/bench/metrics/least_squares.hpp"
#include "haptic/bench/report/record_units.hpp"
#include "haptic/bench/report/slice_merge.hpp"
#include "haptic/bench/report/report_table.hpp"
#include "haptic/errors.hpp"
#include "haptic/scene.hpp"

namespace haptic::bench {

nlohmann::json report_head(const std::vector<SceneMatrix>& matrix, std::size_t runs_total, nlohmann::json cells,
                           std::optional<Shard> shard) {
  nlohmann::json bench = {{"matrix", to_json(matrix)}, {"runs_total", runs_total}};
  if (shard) bench["shard"] = std::to_string(shard->index) + "/" + std::to_string(shard->count);
  return {{"bench", bench}, {"units", run_record_units()}, {"cells", std::move(cells)}, {"runs", nlohmann::json::array()}};
}

nlohmann::json make_report(const std::vector<SceneMatrix>& matrix, std::size_t runs_total,
                           std::vector<nlohmann::json> runs, std::optional<Shard> shard) {
  nlohmann::json all = std::move(runs);
  nlohmann::json report = report_head(matrix, runs_total, cells(all), shard);
  report["runs"] = std::move(all);
  return report;
}

nlohmann::json merge_reports(const std::vector<nlohmann::json>& reports, const std::vector<std::string>& files) {
  if (reports.empty()) throw Error("bench merge: no input reports");
  std::vector<SliceFile> slices;
  for (std::size_t r = 0; r < reports.size(); ++r) {
    SliceFile s;
    s.file = r < files.size() ? files[r] : "input " + std::to_string(r + 1);
    const nlohmann::json& report = reports[r];
    if (!report.is_object() || !report.contains("bench") || !report["bench"].is_object() ||
        !report["bench"].contains("matrix") || !report["bench"].contains("runs_total") ||
        !report["bench"]["runs_total"].is_number_unsigned() || !report.contains("runs") || !report["runs"].is_array())
      throw Error("bench merge: " + s.file + ": not the JSON of `haptic bench --json` (no \"bench\" matrix or no \"runs\")");
    s.request = {{"matrix", report["bench"]["matrix"]}, {"runs_total", report["bench"]["runs_total"]}};
    for (const auto& run : report["runs"]) {
      if (!run.is_object() || !run.contains("run_index") || !run["run_index"].is_number_unsigned())
        throw Error("bench merge: " + s.file + ": a run without its run_index");
      s.positions.push_back(run["run_index"].get<std::size_t>());
      s.items.push_back(run);
    }
    slices.push_back(std::move(s));
  }
  const nlohmann::json& matrix = reports[0]["bench"]["matrix"];
  const std::size_t total = reports[0]["bench"]["runs_total"].get<std::size_t>();
  nlohmann::json ordered = join_slices(slices, total, "bench merge", "run", "benchmark matrix");
  return {{"bench", {{"matrix", matrix}, {"runs_total", total}}}, {"units", run_record_units()},
          {"cells", cells(ordered)}, {"runs", ordered}};
}

std::string report_table(const nlohmann::json& report) {
  ReportTable table;
  for (const auto& run : report["runs"]) table.add(run);
  return table.render();
}

nlohmann::json read_json_file(const std::string& path) { return read_json_document(path, "JSON report"); }

}  // namespace haptic::bench
