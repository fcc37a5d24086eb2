#include "haptic/bench/perf/perf_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "haptic/bench/report/table.hpp"
#include "haptic/errors.hpp"

namespace haptic::bench {
// Named, so that the helpers do not meet another file's in a unity build.
namespace perf_compare_detail {
namespace {

constexpr double kNoRatio = std::numeric_limits<double>::quiet_NaN();

// A speed (simulated s per wall s) is better higher; a time or cost better lower.
bool is_speed(const std::string& figure) { return figure.find("x_realtime") != std::string::npos; }
bool is_time(const std::string& figure) {
  return figure.find("_us") != std::string::npos || figure.find("ns_per_") != std::string::npos ||
         figure.find("ratio_to_analytic_plane") != std::string::npos;
}

// An array's element by what it is of: its scene, case name or rate.
std::string element_label(const nlohmann::json& element, std::size_t index) {
  if (element.is_object()) {
    for (const char* key : {"scene", "name"})
      if (element.contains(key) && element[key].is_string()) return element[key].get<std::string>();
    if (element.contains("rate_hz") && element["rate_hz"].is_number()) {
      char text[32];
      std::snprintf(text, sizeof text, "%g Hz", element["rate_hz"].get<double>());
      return text;
    }
  }
  return std::to_string(index);
}

bool is_label_key(const std::string& key) { return key == "kind" || key == "scene" || key == "name" || key == "rate_hz"; }

// `sep` joins the next key: "." inside an object, " " after an array's label.
void flatten(const nlohmann::json& j, const std::string& path, const char* sep,
             std::vector<std::pair<std::string, double>>& out) {
  if (j.is_number()) {
    if (is_speed(path) || is_time(path)) out.emplace_back(path, j.get<double>());
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (is_label_key(key)) continue;
      flatten(value, path.empty() ? key : path + sep + key, ".", out);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) flatten(j[i], path + " " + element_label(j[i], i), " ", out);
  }
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string kind_phrase(const std::string& kind) {
  return kind.empty() ? "not a `haptic perf --json` file" : "a `" + kind + " --json` file";
}

}  // namespace
}  // namespace perf_compare_detail

namespace d = perf_compare_detail;

std::string perf_kind(const nlohmann::json& figures) {
  if (!figures.is_object()) return "";
  if (figures.contains("kind"))
    return figures["kind"].is_string() ? figures["kind"].get<std::string>() : std::string();
  if (figures.contains("simulation") && figures["simulation"].is_array()) return kPerfSimulationKind;
  if (figures.contains("cases") && figures["cases"].is_array() && figures.contains("analytic_plane"))
    return kPerfCollisionKind;
  return "";
}

std::vector<std::pair<std::string, double>> perf_figures(const nlohmann::json& figures) {
  std::vector<std::pair<std::string, double>> out;
  d::flatten(figures, "", ".", out);
  return out;
}

void check_perf_base(const nlohmann::json& base, const std::string& kind, const std::vector<std::string>& scenes,
                     bool servo, const std::string& base_name) {
  const std::string where = "--compare " + base_name + ": ";
  const std::string base_kind = perf_kind(base);
  if (base_kind != kPerfSimulationKind && base_kind != kPerfCollisionKind)
    throw Error(where + "not a `haptic perf --json` file (save one with `haptic perf --json " + base_name + "`)");
  if (base_kind != kind)
    throw Error(where + d::kind_phrase(base_kind) + ", and this run is `" + kind + "`; compare like with like");
  if (kind != kPerfSimulationKind) return;
  std::vector<std::string> missing;
  for (const auto& entry : base.value("simulation", nlohmann::json::array())) {
    const std::string scene = entry.is_object() ? entry.value("scene", "") : "";
    if (std::find(scenes.begin(), scenes.end(), scene) == scenes.end()) missing.push_back(scene);
  }
  if (!missing.empty())
    throw Error(where + "the base measured scene(s) " + d::join(missing) + ", which this run does not (it measures " +
                d::join(scenes) + "); give the base's scenes");
  if (base.contains("servo") && !servo)
    throw Error(where + "the base has the servo loop's figures; this run does not measure them (add --servo)");
}

std::vector<FigureRatio> compare_perf(const nlohmann::json& base, const nlohmann::json& now,
                                      const std::string& base_name) {
  const std::string where = "--compare " + base_name + ": ";
  const std::string base_kind = perf_kind(base), now_kind = perf_kind(now);
  if (base_kind.empty() || base_kind != now_kind)
    throw Error(where + d::kind_phrase(base_kind) + ", and this run is " + d::kind_phrase(now_kind) +
                "; compare like with like");
  std::map<std::string, double> current;
  for (const auto& [name, value] : perf_figures(now)) current.emplace(name, value);
  std::vector<FigureRatio> out;
  std::vector<std::string> missing;
  for (const auto& [name, value] : perf_figures(base)) {
    const auto it = current.find(name);
    if (it == current.end()) {
      missing.push_back(name);
      continue;
    }
    FigureRatio r;
    r.figure = name;
    r.base = value;
    r.now = it->second;
    r.ratio = r.base != 0.0 ? r.now / r.base : d::kNoRatio;
    if (d::is_speed(name)) r.speedup = r.ratio;
    else r.speedup = r.now != 0.0 ? r.base / r.now : d::kNoRatio;
    out.push_back(r);
  }
  if (!missing.empty())
    throw Error(where + "the base has figures this run lacks: " + d::join(missing) +
                " (run with the base's scenes and options)");
  return out;
}

std::string format_comparison(const std::vector<FigureRatio>& rows) {
  Table table({"figure", "base", "now", "now/base", "speed-up"});
  table.left_align(0);
  for (const auto& r : rows)
    table.add_row({r.figure, fixed(r.base, 3), fixed(r.now, 3), fixed(r.ratio, 3), fixed(r.speedup, 2)});
  return table.render();
}

}  // namespace haptic::bench
