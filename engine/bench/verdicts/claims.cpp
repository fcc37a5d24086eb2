#include "haptic/bench/verdicts/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "haptic/bench/report/table.hpp"
#include "haptic/bench/statistics.hpp"
#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic::bench {
namespace {

using nlohmann::json;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// A row's figure in SI: a number as it is, or a quantity with its unit ("5 N/mm").
double si(const json& v, const std::string& where) {
  try {
    if (v.is_number()) return v.get<double>();
    if (v.is_string()) return parse_quantity(v.get<std::string>()).si;
  } catch (const UnitError& e) {
    throw Error(where + ": " + e.what());
  }
  throw Error(where + ": expected a number or a quantity such as \"5 N/mm\", found " + v.dump());
}

std::string show(double v, const std::string& unit) {
  if (std::isnan(v)) return "-";
  const double scale = unit.empty() ? 1.0 : parse_quantity("1 " + unit).si;
  char b[64];
  std::snprintf(b, sizeof b, "%.3g%s%s", v / scale, unit.empty() ? "" : " ", unit.c_str());
  return b;
}

double number(const json& run, const std::string& key) {
  const auto it = run.find(key);
  return it != run.end() && it->is_number() ? it->get<double>() : kNaN;
}

const json& field(const json& c, const char* key, const std::string& where) {
  const auto it = c.find(key);
  if (it == c.end()) throw Error(where + "." + key + ": required for this claim's definition");
  return *it;
}

bool within_limits(const json& run) { return !run.contains("flags") || run["flags"].empty(); }

// "stable", "stable, force_limited", "unstable: bouncing".
std::string stability_text(const json& run) {
  if (run.contains("error")) return "error";
  std::string s = run.value("stable", false) ? "stable" : "unstable: " + run.value("instability", std::string("?"));
  if (run.contains("flags"))
    for (const auto& f : run["flags"]) s += ", " + f.get<std::string>();
  return s;
}

struct Row {
  const json* row;
  std::string where;
  const ClaimDefinition* def;
  std::string metric, unit;
};

// How far a value is from meeting a numeric row: >= 0 meets it.
double margin(const Row& r, double value) {
  if (std::isnan(value)) return -std::numeric_limits<double>::infinity();
  const json& c = *r.row;
  switch (r.def->test) {
    case ClaimTest::near: {
      const double target = si(field(c, "near", r.where), r.where + ".near");
      return 1.0 - std::abs(value - target) / (c.value("tolerance", 0.1) * std::abs(target));
    }
    case ClaimTest::at_most: {
      const double target = si(field(c, "at_most", r.where), r.where + ".at_most");
      return (target - value) / std::max(std::abs(target), 1e-300);
    }
    case ClaimTest::at_least: {
      const double target = si(field(c, "at_least", r.where), r.where + ".at_least");
      return (value - target) / std::max(std::abs(target), 1e-300);
    }
    default:
      return -std::numeric_limits<double>::infinity();
  }
}

// The test of a numeric row on one value.
bool meets(const Row& r, double value) {
  if (std::isnan(value)) return false;
  const json& c = *r.row;
  switch (r.def->test) {
    case ClaimTest::near: {
      const double target = si(field(c, "near", r.where), r.where + ".near");
      return std::abs(value - target) <= c.value("tolerance", 0.1) * std::abs(target);
    }
    case ClaimTest::at_most:
      return value <= si(field(c, "at_most", r.where), r.where + ".at_most");
    case ClaimTest::at_least:
      return value >= si(field(c, "at_least", r.where), r.where + ".at_least");
    default:
      return false;
  }
}

// Per-object values in the order of the objects' desired stiffness, and the
// smallest ratio between neighbours.
struct Ranking {
  std::vector<double> values;
  double smallest_step = kNaN;
  bool told_apart = false;
};

Ranking ranking(const json& run, const std::string& key, double weber) {
  std::vector<std::pair<double, double>> v;  // (desired, measured)
  if (run.contains("objects"))
    for (const auto& o : run["objects"]) v.push_back({number(o, "desired_stiffness"), number(o, key)});
  std::sort(v.begin(), v.end());
  Ranking r;
  for (const auto& [d, m] : v) r.values.push_back(m);
  // A wall without a figure cannot be ranked: no step, not told apart.
  if (v.size() < 2 || std::any_of(r.values.begin(), r.values.end(), [](double x) { return !std::isfinite(x); }))
    return r;
  r.told_apart = true;
  for (std::size_t i = 1; i < v.size(); ++i) {
    const double step = v[i].second / v[i - 1].second;
    r.smallest_step = std::isnan(r.smallest_step) ? step : std::min(r.smallest_step, step);
    r.told_apart = r.told_apart && step > 1.0 + weber;
  }
  return r;
}

std::string ranking_text(const Ranking& r, const std::string& unit, double weber) {
  char b[96];
  std::snprintf(b, sizeof b, "steps %.2fx (>%.2fx)", r.smallest_step, 1.0 + weber);
  std::string values;
  for (double v : r.values) values += (values.empty() ? "" : " < ") + show(v, unit);
  return std::isnan(r.smallest_step) ? values : b;
}

bool in_cell(const json& run, const std::string& scene, const std::string& stabilizer, double k, bool from_scene) {
  if (run.value("scene", "") != scene || run.value("stabilizer", "") != stabilizer || run.contains("error"))
    return false;
  if (from_scene) return run.value("desired_stiffness_from_scene", false);
  return !std::isnan(k) && run["desired_stiffness"].is_number() &&
         std::abs(run["desired_stiffness"].get<double>() - k) <= 1e-9 * k;
}

// The scene's own hand among a cell's runs: operator sample 0, its first seed.
const json* own_hand(const std::vector<const json*>& cell) {
  const json* own = nullptr;
  for (const json* r : cell)
    if (r->value("operator_sample", 0) == 0 &&
        (!own || (*r)["seed"].get<std::uint64_t>() < (*own)["seed"].get<std::uint64_t>()))
      own = r;
  return own;
}

// The hand of a run, across stabilizers and stiffnesses: (operator sample, seed).
std::pair<int, std::uint64_t> hand_of(const json& run) {
  return {run.value("operator_sample", 0), run["seed"].get<std::uint64_t>()};
}

// §IX: the stabilizers that display >= t on both measures, stably, per hand.
void check_only_family(const BenchScene& b, const json& report, const Row& r, ClaimResult& out) {
  const json& c = *r.row;
  const double t = si(field(c, "at_least", r.where), r.where + ".at_least");
  std::set<std::string> family;
  for (const auto& f : field(c, "family", r.where)) family.insert(f.get<std::string>());
  // hand -> stabilizers that display >= t at some K >= t.
  std::map<std::pair<int, std::uint64_t>, std::set<std::string>> displays;
  std::set<std::pair<int, std::uint64_t>> hands;
  for (const auto& run : report["runs"]) {
    if (run.value("scene", "") != b.scene.name || run.contains("error") || !run["desired_stiffness"].is_number() ||
        run["desired_stiffness"].get<double>() < t * (1 - 1e-9))
      continue;
    hands.insert(hand_of(run));
    // A relative 1e-6 for rounding: a 3 N/mm spring measures 2999.9999999999995 N/m.
    const double at_least = t * (1 - 1e-6);
    if (run.value("stable", false) && within_limits(run) && number(run, "first_touch_rate_hardness") >= at_least &&
        number(run, "displayed_stiffness") >= at_least)
      displays[hand_of(run)].insert(run["stabilizer"].get<std::string>());
  }
  out.found = !hands.empty();
  if (!out.found) return;
  const auto holds = [&](const std::pair<int, std::uint64_t>& hand) {
    const auto& d = displays[hand];
    return !d.empty() && std::all_of(d.begin(), d.end(), [&](const std::string& s) { return family.count(s) > 0; });
  };
  for (const auto& h : hands) {
    ++out.runs;
    out.holds += holds(h);
  }
  const auto own = *hands.begin();  // ordered by (operator sample, seed): the scene's own hand first
  out.agrees = holds(own);
  // Closer to holding: fewer stabilizers outside the family display it, and some in it do.
  const auto& d = displays[own];
  out.score = -static_cast<double>(std::count_if(d.begin(), d.end(), [&](const std::string& s) { return !family.count(s); })) -
              (std::any_of(d.begin(), d.end(), [&](const std::string& s) { return family.count(s) > 0; }) ? 0.0 : 1.0);
  std::string names;
  for (const auto& s : displays[own]) names += (names.empty() ? "" : ", ") + s;
  out.measured = names.empty() ? "none displays" : names;
  out.detail = "stably displaying first-touch H_R and k_d >= " + show(t, "N/mm") + " (the scene's own hand): " +
               (names.empty() ? "none" : names);
}

ClaimResult check_row(const BenchScene& b, const json& report, const json& c, std::size_t index) {
  const std::string where = b.file.generic_string() + ": _claims." + std::to_string(index);
  if (!c.is_object() || !c.contains("definition") || !c["definition"].is_string())
    throw Error(where + ": a claim names its \"definition\" (`haptic claims definitions` lists them)");
  Row r{&c, where, &claim_definition(c["definition"].get<std::string>(), where + ".definition"),
        c.value("metric", std::string()), c.value("unit", std::string())};
  if (r.metric.empty()) r.metric = r.def->metric;
  ClaimResult out;
  out.scene = b.scene.name;
  out.definition = r.def;
  out.row = c;
  out.paper = c.value("paper", "");
  out.stabilizer = c.value("stabilizer", "");
  const bool from_scene = c.contains("stiffness") && c["stiffness"] == "scene";
  if (c.contains("stiffness") && !from_scene) out.stiffness = si(c["stiffness"], where + ".stiffness");
  const std::string cell_name =
      out.stabilizer + (from_scene ? "" : std::isnan(out.stiffness) ? "" : " " + show(out.stiffness, "N/mm"));
  out.label = c.value("claim", (cell_name.empty() ? "" : cell_name + ": ") + r.def->title);

  if (r.def->test == ClaimTest::only_family) {
    check_only_family(b, report, r, out);
    if (!out.found) out.measured = "(not run)";
    return out;
  }
  std::vector<const json*> cell;
  for (const auto& run : report["runs"])
    if (in_cell(run, b.scene.name, out.stabilizer, out.stiffness, from_scene)) cell.push_back(&run);
  out.found = !cell.empty();
  out.runs = cell.size();
  if (!out.found) {
    out.measured = "(not run)";
    return out;
  }
  const json* mine = own_hand(cell);
  const json& own = mine ? *mine : *cell[0];
  switch (r.def->test) {
    case ClaimTest::stable:
    case ClaimTest::unstable: {
      const bool want = r.def->test == ClaimTest::stable;
      const auto holds = [&](const json& run) {
        return want ? run.value("stable", false) && within_limits(run) : !run.value("stable", false);
      };
      for (const json* run : cell) out.holds += holds(*run);
      out.agrees = holds(own);
      out.score = out.agrees ? 0.0 : -1.0;
      out.measured = stability_text(own);
      out.detail = own.value("stability_reason", "");
      break;
    }
    case ClaimTest::ranked: {
      const std::string key = r.metric.rfind("objects.", 0) == 0 ? r.metric.substr(8) : r.metric;
      const double weber = c.value("weber_fraction", kStiffnessWeberFraction);
      for (const json* run : cell) out.holds += ranking(*run, key, weber).told_apart;
      const Ranking mine = ranking(own, key, weber);
      out.agrees = mine.told_apart;
      out.score = std::isnan(mine.smallest_step) ? -std::numeric_limits<double>::infinity()
                                                 : mine.smallest_step - (1.0 + weber);
      out.measured = ranking_text(mine, r.unit, weber);
      for (double v : mine.values) out.detail += (out.detail.empty() ? "" : " < ") + show(v, r.unit);
      break;
    }
    default: {
      for (const json* run : cell) out.holds += meets(r, number(*run, r.metric));
      const double value = number(own, r.metric);
      out.agrees = meets(r, value);
      out.score = margin(r, value);
      out.measured = r.metric == "cycles_to_converge" && std::isnan(value) ? "never" : show(value, r.unit);
      if (own.contains("null_reasons") && own["null_reasons"].contains(r.metric))
        out.detail = own["null_reasons"][r.metric].get<std::string>();
      break;
    }
  }
  return out;
}

}  // namespace

std::vector<ClaimResult> check_claims(const std::vector<BenchScene>& scenes, const nlohmann::json& report) {
  std::vector<ClaimResult> out;
  for (const auto& b : scenes)
    for (std::size_t i = 0; i < b.claims.size(); ++i) {
      out.push_back(check_row(b, report, b.claims[i], i));
      out.back().row_index = i;
    }
  return out;
}

std::string claims_table(const std::vector<ClaimResult>& results) {
  if (results.empty()) return "";
  Table t({"scene", "claim", "paper", "measured (own hand)", "agrees", "holds for"});
  for (std::size_t c : {1, 2, 3}) t.left_align(c);
  std::size_t agree = 0, run = 0;
  for (const auto& r : results) {
    std::string holds = "-";
    if (r.found && r.runs > 1) {
      const auto ci = wilson_interval(r.holds, r.runs);
      char b[64];
      std::snprintf(b, sizeof b, "%.0f%% [%.0f-%.0f] of %zu", 100.0 * double(r.holds) / double(r.runs),
                    100 * ci.first, 100 * ci.second, r.runs);
      holds = b;
    }
    t.add_row({cut_to_width(r.scene, 12), cut_to_width(r.label, 46), cut_to_width(r.paper, 20),
               cut_to_width(r.measured, 30),
               !r.found ? "n/a" : r.agrees ? "yes" : "NO", holds});
    run += r.found;
    agree += r.found && r.agrees;
  }
  std::string out = t.render();
  out += std::to_string(agree) + " of " + std::to_string(run) + " claims agree";
  if (run < results.size())
    out += " (" + std::to_string(results.size() - run) + " more not run: their stabilizer or stiffness is not in "
           "this bench)";
  out += "\n  agrees: the scene's own hand (operator sample 0, its first seed) meets the paper's figure\n"
         "  holds for: the share of the cell's hands and seeds that do (--operators N), 95 % Wilson interval\n"
         "  definitions, measures and mechanisms: docs/claims.md\n";
  return out;
}

}  // namespace haptic::bench
