#include "haptic/bench/report/report_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "haptic/bench/report/table.hpp"
#include "haptic/bench/statistics.hpp"

namespace haptic::bench {
namespace {

// The columns of medians, in the table's order (settle is apart: "never").
constexpr ReportTable::Column kColumns[] = {
    {"displayed_stiffness", 1e-3, 2}, {"first_touch_rate_hardness", 1e-3, 2}, {"peak_force", 1, 2},
    {"energy_generated", 1e3, 2},     {"oscillation_peak_to_peak", 1e3, 3},   {"felt_vibration", 1, 3},
    {"boundary_shift", 1e3, 2},       {"exit_force_jump", 1, 2},              {"cycles_to_converge", 1, 0}};
constexpr std::size_t kColumnCount = std::size(kColumns);

double num(const nlohmann::json& run, const char* key) {
  if (!run.contains(key) || !run[key].is_number()) return std::numeric_limits<double>::quiet_NaN();
  return run[key].get<double>();
}

// The median of a column in the table's unit (scaled before the median, as the value is shown).
double scaled_median(const std::vector<double>& raw, double scale) {
  std::vector<double> v;
  v.reserve(raw.size());
  for (double x : raw) v.push_back(x * scale);
  return median(v);
}

// Median settling time; "never" when the median run never settled.
std::string settle(std::vector<double> v) {
  if (v.empty()) return "-";
  std::sort(v.begin(), v.end());
  const double m = v[v.size() / 2];
  return std::isinf(m) ? "never" : fixed(m, 2);
}

}  // namespace

void ReportTable::add(const nlohmann::json& run) {
  const std::string scene = run.value("scene", "?");
  auto s = std::find_if(scenes_.begin(), scenes_.end(), [&](const Scene& x) { return x.name == scene; });
  if (s == scenes_.end()) {
    scenes_.push_back({scene, {}, {}});
    s = scenes_.end() - 1;
  }
  const std::string key = run["desired_stiffness"].dump() + "|" + run.value("stabilizer", "?") + "|" +
                          (run.value("desired_stiffness_from_scene", false) ? "scene" : "");
  auto [it, added] = s->index.try_emplace(key, s->rows.size());
  if (added) {
    Row r;
    r.stabilizer = run.value("stabilizer", "?");
    r.from_scene = run.value("desired_stiffness_from_scene", false);
    r.desired_stiffness = num(run, "desired_stiffness");
    r.seed = run.value("seed", 0);
    r.first_instability = run.value("instability", std::string("?"));
    r.first_limited = run.contains("flags") && !run["flags"].empty();  // the device's limits decided it
    r.values.resize(kColumnCount);
    s->rows.push_back(std::move(r));
  }
  Row& row = s->rows[it->second];
  ++row.runs;
  for (std::size_t c = 0; c < kColumnCount; ++c) row.values[c].push_back(num(run, kColumns[c].key));
  if (run.contains("error")) {
    row.errors.push_back(run.value("stabilizer", "?") + ": " + run["error"].get<std::string>());
    return;
  }
  ++row.n;
  const bool stable = run.value("stable", false);
  row.ok += stable ? 1 : 0;
  row.settle.push_back(run.contains("settling_time") && run["settling_time"].is_number()
                           ? run["settling_time"].get<double>()
                           : std::numeric_limits<double>::infinity());
  // Failing operator samples, for replay (the first 12; the row's count says how many more).
  if (!stable && row.n - row.ok <= 12)
    row.failing.push_back(std::to_string(run.value("operator_sample", 0)) +
                          (run.value("seed", 0) != row.seed ? "/seed " + std::to_string(run.value("seed", 0)) : ""));
}

std::string ReportTable::render() const {
  std::string out;
  for (const Scene& scene : scenes_) {
    Table t({"K [N/mm]", "stabilizer", "stable", "k_d [N/mm]", "H_R1 [N/mm]", "F_peak [N]", "E_gen [mJ]",
             "osc p-p [mm]", "vib [N]", "settle [s]", "shift [mm]", "exit jump [N]", "cycles"});
    std::vector<std::string> errors, failing;
    for (const Row& row : scene.rows) {
      errors.insert(errors.end(), row.errors.begin(), row.errors.end());
      std::string stable;
      if (row.n == 0) stable = "error";
      else if (row.runs == 1)
        stable = !row.ok ? "NO " + row.first_instability : row.first_limited ? "yes, limited" : "yes";
      else {
        // The stable fraction with its 95 % Wilson interval; the failing
        // operator samples are listed under the table for replay.
        const auto ci = wilson_interval(static_cast<std::size_t>(row.ok), static_cast<std::size_t>(row.n));
        char text[64];
        std::snprintf(text, sizeof text, "%d/%d %.0f%% [%.0f-%.0f]", row.ok, row.n, 100.0 * row.ok / row.n,
                      100 * ci.first, 100 * ci.second);
        stable = text;
        std::string list;
        for (const auto& f : row.failing) list += (list.empty() ? "" : ", ") + f;
        if (!list.empty())
          failing.push_back(row.stabilizer + " at " +
                            (row.from_scene ? std::string("the scene's stiffness")
                                            : fixed(row.desired_stiffness * 1e-3, 2) + " N/mm") +
                            ": operator samples " + list + (row.n - row.ok > 12 ? ", ..." : ""));
      }
      std::vector<std::string> cells{row.from_scene ? "scene" : fixed(row.desired_stiffness * 1e-3, 2),
                                     row.stabilizer, stable};
      for (std::size_t c = 0; c + 1 < kColumnCount; ++c) {
        cells.push_back(fixed(scaled_median(row.values[c], kColumns[c].scale), kColumns[c].digits));
        if (c == 5) cells.push_back(settle(row.settle));  // after vib
      }
      const double cycles = scaled_median(row.values[kColumnCount - 1], 1);
      cells.push_back(std::isnan(cycles) ? "never" : fixed(cycles, 0));
      t.add_row(std::move(cells));
    }
    out += scene.name + "\n" + t.render();
    for (const auto& e : errors) out += "  error: " + e + "\n";
    if (!failing.empty()) {
      out += "  unstable (replay one with `haptic run SCENE --operator-sample K`):\n";
      for (const auto& f : failing) out += "    " + f + "\n";
    }
    out += "\n";
  }
  return out;
}

}  // namespace haptic::bench
