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

nlohmann::json cells(const nlohmann::json& runs) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const nlohmann::json*>> groups;
  for (const auto& r : runs) {
    const std::string key = r.value("scene", "") + "|" + r.value("stabilizer", "") + "|" +
                            (r.contains("desired_stiffness") ? r["desired_stiffness"].dump() : "null") +
                            (r.value("desired_stiffness_from_scene", false) ? "|scene" : "");
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  const auto number = [](const nlohmann::json& r, const char* key) {
    return r.contains(key) && r[key].is_number() ? r[key].get<double>() : std::nan("");
  };
  nlohmann::json out = nlohmann::json::array();
  for (const auto& key : order) {
    const auto& g = groups[key];
    const nlohmann::json& first = *g.front();
    std::size_t n = 0, stable = 0, errors = 0;
    nlohmann::json failing = nlohmann::json::array();
    std::map<std::string, std::size_t> kinds;
    std::vector<double> kd, hr, vib, energy;
    for (const auto* r : g) {
      if (r->contains("error")) {
        ++errors;
        continue;
      }
      ++n;
      if ((*r)["stable"].get<bool>()) ++stable;
      else failing.push_back({{"operator_sample", r->value("operator_sample", 0)}, {"seed", (*r)["seed"]},
                              {"instability", r->value("instability", std::string("?"))}});
      ++kinds[r->value("instability", std::string("none"))];
      kd.push_back(number(*r, "displayed_stiffness"));
      hr.push_back(number(*r, "rate_hardness"));
      vib.push_back(number(*r, "felt_vibration"));
      energy.push_back(number(*r, "energy_generated"));
    }
    const auto ci = wilson_interval(stable, n);
    out.push_back({{"scene", first.value("scene", "")},
                   {"stabilizer", first.value("stabilizer", "")},
                   {"desired_stiffness", first.contains("desired_stiffness") ? first["desired_stiffness"] : nlohmann::json()},
                   {"desired_stiffness_from_scene", first.value("desired_stiffness_from_scene", false)},
                   {"operators", n},
                   {"errors", errors},
                   {"stable_fraction", n ? nlohmann::json(static_cast<double>(stable) / static_cast<double>(n)) : nlohmann::json()},
                   {"stable_fraction_ci95", {ci.first, ci.second}},
                   {"failing", failing},
                   {"instabilities", kinds},
                   {"displayed_stiffness", median_iqr(kd)},
                   {"rate_hardness", median_iqr(hr)},
                   {"felt_vibration", median_iqr(vib)},
                   {"energy_generated", median_iqr(energy)}});
  }
  return out;
}

}  // namespace haptic::bench
