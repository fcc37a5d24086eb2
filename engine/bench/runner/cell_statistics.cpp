#include "haptic/bench/runner/cell_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace haptic::bench {

nlohmann::json median_iqr(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return {{"median", nullptr}, {"iqr", {nullptr, nullptr}}};
  std::sort(v.begin(), v.end());
  return {{"median", interpolated_quantile(v, 0.5)},
          {"iqr", {interpolated_quantile(v, 0.25), interpolated_quantile(v, 0.75)}}};
}

void CellStatistics::add(const nlohmann::json& r) {
  const std::string key = r.value("scene", "") + "|" + r.value("stabilizer", "") + "|" +
                          (r.contains("desired_stiffness") ? r["desired_stiffness"].dump() : "null") +
                          (r.value("desired_stiffness_from_scene", false) ? "|scene" : "");
  auto [it, added] = index_.try_emplace(key, cells_.size());
  if (added) {
    Cell c;
    c.scene = r.value("scene", "");
    c.stabilizer = r.value("stabilizer", "");
    c.desired_stiffness = r.contains("desired_stiffness") ? r["desired_stiffness"] : nlohmann::json();
    c.from_scene = r.value("desired_stiffness_from_scene", false);
    cells_.push_back(std::move(c));
  }
  Cell& c = cells_[it->second];
  if (r.contains("error")) {
    ++c.errors;
    return;
  }
  const auto number = [&r](const char* k) { return r.contains(k) && r[k].is_number() ? r[k].get<double>() : std::nan(""); };
  ++c.n;
  if (r["stable"].get<bool>()) ++c.stable;
  else c.failing.push_back({r.value("operator_sample", 0), r["seed"], r.value("instability", std::string("?"))});
  ++c.kinds[r.value("instability", std::string("none"))];
  c.kd.push_back(number("displayed_stiffness"));
  c.hr.push_back(number("rate_hardness"));
  c.vib.push_back(number("felt_vibration"));
  c.energy.push_back(number("energy_generated"));
}

nlohmann::json CellStatistics::to_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const Cell& c : cells_) {
    nlohmann::json failing = nlohmann::json::array();
    for (const auto& f : c.failing)
      failing.push_back({{"operator_sample", f.operator_sample}, {"seed", f.seed}, {"instability", f.instability}});
    const auto ci = wilson_interval(c.stable, c.n);
    out.push_back({{"scene", c.scene},
                   {"stabilizer", c.stabilizer},
                   {"desired_stiffness", c.desired_stiffness},
                   {"desired_stiffness_from_scene", c.from_scene},
                   {"operators", c.n},
                   {"errors", c.errors},
                   {"stable_fraction",
                    c.n ? nlohmann::json(static_cast<double>(c.stable) / static_cast<double>(c.n)) : nlohmann::json()},
                   {"stable_fraction_ci95", {ci.first, ci.second}},
                   {"failing", failing},
                   {"instabilities", c.kinds},
                   {"displayed_stiffness", median_iqr(c.kd)},
                   {"rate_hardness", median_iqr(c.hr)},
                   {"felt_vibration", median_iqr(c.vib)},
                   {"energy_generated", median_iqr(c.energy)}});
  }
  return out;
}

nlohmann::json cells(const nlohmann::json& runs) {
  CellStatistics statistics;
  for (const auto& r : runs) statistics.add(r);
  return statistics.to_json();
}

}  // namespace haptic::bench
