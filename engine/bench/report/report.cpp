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
#include "haptic/bench/report/table.hpp"
#include "haptic/errors.hpp"
#include "haptic/scene.hpp"

namespace haptic::bench {

nlohmann::json make_report(const std::vector<SceneMatrix>& matrix, std::size_t runs_total,
                           std::vector<nlohmann::json> runs, std::optional<Shard> shard) {
  nlohmann::json bench = {{"matrix", to_json(matrix)}, {"runs_total", runs_total}};
  if (shard) bench["shard"] = std::to_string(shard->index) + "/" + std::to_string(shard->count);
  nlohmann::json all = std::move(runs);
  return {{"bench", bench}, {"units", run_record_units()}, {"cells", cells(all)}, {"runs", std::move(all)}};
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

namespace {

double num(const nlohmann::json& run, const char* key) {
  if (!run.contains(key) || !run[key].is_number()) return std::numeric_limits<double>::quiet_NaN();
  return run[key].get<double>();
}

std::string med(const std::vector<nlohmann::json>& runs, const char* key, double scale, int digits) {
  std::vector<double> v;
  for (const auto& r : runs) v.push_back(num(r, key) * scale);
  return fixed(median(v), digits);
}

// Median settling time; "never" when the median run never settled.
std::string settle(const std::vector<nlohmann::json>& runs) {
  std::vector<double> v;
  for (const auto& r : runs)
    if (!r.contains("error")) v.push_back(r.contains("settling_time") && r["settling_time"].is_number()
                                              ? r["settling_time"].get<double>()
                                              : std::numeric_limits<double>::infinity());
  if (v.empty()) return "-";
  std::sort(v.begin(), v.end());
  const double m = v[v.size() / 2];
  return std::isinf(m) ? "never" : fixed(m, 2);
}

}  // namespace

std::string report_table(const nlohmann::json& report) {
  // Group by scene, then by (stiffness, stabilizer) in run order.
  std::vector<std::string> scenes;
  std::map<std::string, std::vector<std::pair<std::string, std::vector<nlohmann::json>>>> groups;
  for (const auto& run : report["runs"]) {
    const std::string scene = run.value("scene", "?");
    if (std::find(scenes.begin(), scenes.end(), scene) == scenes.end()) scenes.push_back(scene);
    const std::string key = run["desired_stiffness"].dump() + "|" + run.value("stabilizer", "?") + "|" +
                            (run.value("desired_stiffness_from_scene", false) ? "scene" : "");
    auto& list = groups[scene];
    auto it = std::find_if(list.begin(), list.end(), [&](const auto& g) { return g.first == key; });
    if (it == list.end()) list.push_back({key, {run}});
    else it->second.push_back(run);
  }
  std::string out;
  for (const auto& scene : scenes) {
    Table t({"K [N/mm]", "stabilizer", "stable", "k_d [N/mm]", "H_R1 [N/mm]", "F_peak [N]", "E_gen [mJ]",
             "osc p-p [mm]", "vib [N]", "settle [s]", "shift [mm]", "exit jump [N]", "cycles"});
    std::vector<std::string> errors, failing;
    for (const auto& [key, runs] : groups[scene]) {
      const auto& r0 = runs[0];
      std::string stable;
      int ok = 0, n = 0;
      for (const auto& r : runs) {
        if (r.contains("error")) {
          errors.push_back(r.value("stabilizer", "?") + ": " + r["error"].get<std::string>());
          continue;
        }
        ++n;
        ok += r.value("stable", false) ? 1 : 0;
      }
      if (n == 0) stable = "error";
      else if (runs.size() == 1)
        stable = !ok ? "NO " + r0.value("instability", std::string("?"))
                 : r0.contains("flags") && !r0["flags"].empty() ? "yes, limited"  // the device's limits decided it
                                                                : "yes";
      else {
        // The stable fraction with its 95 % Wilson interval; the failing
        // operator samples are listed under the table for replay.
        const auto ci = wilson_interval(static_cast<std::size_t>(ok), static_cast<std::size_t>(n));
        char text[64];
        std::snprintf(text, sizeof text, "%d/%d %.0f%% [%.0f-%.0f]", ok, n, 100.0 * ok / n, 100 * ci.first,
                      100 * ci.second);
        stable = text;
        std::string list;
        std::size_t shown = 0;
        for (const auto& r : runs)
          if (!r.contains("error") && !r.value("stable", false) && shown++ < 12)
            list += (list.empty() ? "" : ", ") + std::to_string(r.value("operator_sample", 0)) +
                    (r.value("seed", 0) != r0.value("seed", 0) ? "/seed " + std::to_string(r.value("seed", 0)) : "");
        if (!list.empty())
          failing.push_back(r0.value("stabilizer", "?") + " at " +
                            (r0.value("desired_stiffness_from_scene", false)
                                 ? std::string("the scene's stiffness")
                                 : fixed(num(r0, "desired_stiffness") * 1e-3, 2) + " N/mm") +
                            ": operator samples " + list + (n - ok > 12 ? ", ..." : ""));
      }
      std::vector<double> cyc;
      for (const auto& r : runs) cyc.push_back(num(r, "cycles_to_converge"));
      const double c = median(cyc);
      std::string k = r0.value("desired_stiffness_from_scene", false) ? "scene" : fixed(num(r0, "desired_stiffness") * 1e-3, 2);
      t.add_row({k, r0.value("stabilizer", "?"), stable, med(runs, "displayed_stiffness", 1e-3, 2),
                 med(runs, "first_touch_rate_hardness", 1e-3, 2), med(runs, "peak_force", 1, 2),
                 med(runs, "energy_generated", 1e3, 2), med(runs, "oscillation_peak_to_peak", 1e3, 3),
                 med(runs, "felt_vibration", 1, 3), settle(runs),
                 med(runs, "boundary_shift", 1e3, 2), med(runs, "exit_force_jump", 1, 2),
                 std::isnan(c) ? "never" : fixed(c, 0)});
    }
    out += scene + "\n" + t.render();
    for (const auto& e : errors) out += "  error: " + e + "\n";
    if (!failing.empty()) {
      out += "  unstable (replay one with `haptic run SCENE --operator-sample K`):\n";
      for (const auto& f : failing) out += "    " + f + "\n";
    }
    out += "\n";
  }
  return out;
}

nlohmann::json read_json_file(const std::string& path) { return read_json_document(path, "JSON report"); }

}  // namespace haptic::bench
