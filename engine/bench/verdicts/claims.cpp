#include "haptic/bench/verdicts/claims.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "haptic/bench/runner/cell_statistics.hpp"
#include "haptic/bench/metrics/least_squares.hpp"
#include "haptic/bench/report/table.hpp"
#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic::bench {
namespace {

double si(const nlohmann::json& v, const std::string& /*where*/) {
  if (v.is_number()) return v.get<double>();
  return parse_quantity(v.get<std::string>()).si;
}

std::string show(double v, const std::string& unit) {
  if (std::isnan(v)) return "-";
  const double scale = unit.empty() ? 1.0 : parse_quantity("1 " + unit).si;
  char b[64];
  std::snprintf(b, sizeof b, "%.3g%s%s", v / scale, unit.empty() ? "" : " ", unit.c_str());
  return b;
}

}  // namespace

std::vector<ClaimResult> check_claims(const std::vector<BenchScene>& scenes, const nlohmann::json& report) {
  std::vector<ClaimResult> out;
  for (const auto& b : scenes)
    for (const auto& c : b.claims) {
      ClaimResult r;
      r.scene = b.scene.name;
      r.claim = c.value("claim", "");
      r.paper = c.value("paper", "");
      const std::string where = b.file.generic_string() + ": _claims";
      const std::string stab = c.value("stabilizer", "");
      const bool from_scene = c.contains("stiffness") && c["stiffness"] == "scene";
      const double k = c.contains("stiffness") && !from_scene ? si(c["stiffness"], where) : std::nan("");
      std::vector<const nlohmann::json*> cell;
      for (const auto& run : report["runs"]) {
        if (run.value("scene", "") != b.scene.name || run.value("stabilizer", "") != stab || run.contains("error"))
          continue;
        if (!std::isnan(k) && !(run["desired_stiffness"].is_number() &&
                                std::abs(run["desired_stiffness"].get<double>() - k) <= 1e-9 * k))
          continue;
        if (from_scene && !run.value("desired_stiffness_from_scene", false)) continue;
        cell.push_back(&run);
      }
      r.found = !cell.empty();
      r.runs = cell.size();
      const std::string metric = c.value("metric", "stable");
      const std::string unit = c.value("unit", "");
      if (!r.found) {
        r.measured = "(not run)";
      } else if (metric == "stable") {
        int ok = 0;
        for (auto* run : cell) ok += (*run)["stable"].get<bool>() ? 1 : 0;
        const bool expect = c.value("expect", true);
        r.measured = ok == static_cast<int>(cell.size()) ? "stable"
                     : ok == 0 ? "unstable"
                               : std::to_string(ok) + "/" + std::to_string(cell.size()) + " stable";
        r.agrees = expect ? ok == static_cast<int>(cell.size()) : ok == 0;
        r.holds = static_cast<std::size_t>(expect ? ok : static_cast<int>(cell.size()) - ok);
        if (cell.size() == 1 && !expect && ok == 0) r.measured += " (" + (*cell[0]).value("stability_reason", "") + ")";
      } else if (metric.rfind("objects.", 0) == 0) {
        // Ranking of the objects by a per-object metric, per seed.
        const std::string key = metric.substr(8);
        int ranked = 0;
        std::string values;
        for (auto* run : cell) {
          std::vector<std::pair<double, double>> v;  // (desired, measured)
          for (const auto& o : (*run)["objects"])
            v.push_back({o["desired_stiffness"].is_number() ? o["desired_stiffness"].get<double>() : NAN,
                         o[key].is_number() ? o[key].get<double>() : NAN});
          std::sort(v.begin(), v.end());
          bool ok = v.size() >= 2;
          for (std::size_t i = 1; i < v.size(); ++i) ok = ok && v[i].second > v[i - 1].second;
          ranked += ok;
          if (run == cell[0])
            for (const auto& [d, m] : v) values += (values.empty() ? "" : " < ") + show(m, unit);
        }
        r.measured = values + (cell.size() > 1 ? " (" + std::to_string(ranked) + "/" + std::to_string(cell.size()) +
                                                     " runs in order)"
                                               : "");
        r.agrees = ranked == static_cast<int>(cell.size());
        r.holds = static_cast<std::size_t>(ranked);
      } else {
        std::vector<double> v;
        for (auto* run : cell) v.push_back((*run)[metric].is_number() ? (*run)[metric].get<double>() : NAN);
        const double m = median(v);
        r.measured = metric == "cycles_to_converge" ? (std::isnan(m) ? "never" : show(m, ""))
                                                    : show(m, unit);
        const auto meets = [&](double value) {
          if (c.contains("near")) {
            const double target = si(c["near"], where), tol = c.value("tolerance", 0.1);
            return std::abs(value - target) <= tol * std::abs(target);
          }
          if (c.contains("between")) return value >= si(c["between"][0], where) && value <= si(c["between"][1], where);
          if (c.contains("at_most")) return value <= si(c["at_most"], where);
          if (c.contains("at_least")) return value >= si(c["at_least"], where);
          return false;
        };
        r.agrees = meets(m);
        for (double value : v) r.holds += meets(value);
      }
      out.push_back(r);
    }
  return out;
}

std::string claims_table(const std::vector<BenchScene>& scenes, const nlohmann::json& report) {
  const auto results = check_claims(scenes, report);
  if (results.empty()) return "";
  Table t({"scene", "claim", "paper", "measured", "agrees", "holds for"});
  int agree = 0;
  for (const auto& r : results) {
    std::string holds = "-";
    if (r.runs > 1) {
      // The share of the cell's operators (and seeds) for which the claim holds, 95 % Wilson interval.
      const auto ci = wilson_interval(r.holds, r.runs);
      char b[64];
      std::snprintf(b, sizeof b, "%.0f%% [%.0f-%.0f] of %zu", 100.0 * r.holds / r.runs, 100 * ci.first, 100 * ci.second,
                    r.runs);
      holds = b;
    }
    t.add_row({r.scene, r.claim, r.paper, r.measured, !r.found ? "n/a" : r.agrees ? "yes" : "NO", holds});
    agree += r.agrees;
  }
  return t.render() + std::to_string(agree) + " of " + std::to_string(results.size()) + " claims agree\n";
}

}  // namespace haptic::bench
