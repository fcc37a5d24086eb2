#include "haptic/bench/verdicts/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <exception>
#include <memory>
#include <optional>
#include <set>

#include "haptic/bench/report/table.hpp"
#include "haptic/bench/statistics.hpp"
#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic::bench {
namespace {

using nlohmann::json;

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

}  // namespace

// A row as the checks read it (named, not in the anonymous namespace: a
// member of ClaimCheck's rows, which have external linkage).
namespace claims_detail {
struct Row {
  const nlohmann::json* row;
  std::string where;
  const ClaimDefinition* def;
  std::string metric, unit;
};
}  // namespace claims_detail

namespace {
using claims_detail::Row;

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

// The hand of a run, across stabilizers and stiffnesses: (operator sample, seed).
std::pair<int, std::uint64_t> hand_of(const json& run) {
  return {run.value("operator_sample", 0), run["seed"].get<std::uint64_t>()};
}

}  // namespace

// One "_claims" row, folded one run at a time. What it keeps does not grow
// with the cell's runs but for §IX's two flags per hand: the counts, and two
// records: the cell's first run and its own-hand candidate (operator sample
// 0, the smallest seed so far). The first error is kept and thrown by
// result(), in row order, as a batch check over every run would throw it.
struct ClaimCheck::RowCheck {
  const BenchScene* b = nullptr;
  std::exception_ptr failed;
  claims_detail::Row r{};
  ClaimResult out;
  bool from_scene = false;
  // only_family (§IX): per hand whether a stabilizer in the family and one
  // outside it display the figure; the own hand (the smallest) by name.
  double t = kNaN;
  std::set<std::string> family;
  struct Displays {
    bool inside = false, outside = false;
  };
  std::map<std::pair<int, std::uint64_t>, Displays> hands;
  std::pair<int, std::uint64_t> own_hand{};
  std::set<std::string> own_names;
  // The other tests.
  std::optional<json> first, own;
  std::string key;  // ranked: the per-object field
  double weber = kNaN;

  RowCheck(const BenchScene& scene, const json& c, std::size_t index) : b(&scene) {
    try {
      start(c, index);
    } catch (...) {
      failed = std::current_exception();
    }
  }

  void start(const json& c, std::size_t index) {
    const std::string where = b->file.generic_string() + ": _claims." + std::to_string(index);
    out.row_index = index;
    out.row = c;
    if (!c.is_object() || !c.contains("definition") || !c["definition"].is_string())
      throw Error(where + ": a claim names its \"definition\" (`haptic claims definitions` lists them)");
    r = Row{&out.row, where, &claim_definition(c["definition"].get<std::string>(), where + ".definition"),
            c.value("metric", std::string()), c.value("unit", std::string())};
    if (r.metric.empty()) r.metric = r.def->metric;
    out.scene = b->scene.name;
    out.definition = r.def;
    out.paper = c.value("paper", "");
    out.stabilizer = c.value("stabilizer", "");
    from_scene = c.contains("stiffness") && c["stiffness"] == "scene";
    if (c.contains("stiffness") && !from_scene) out.stiffness = si(c["stiffness"], where + ".stiffness");
    const std::string cell_name =
        out.stabilizer + (from_scene ? "" : std::isnan(out.stiffness) ? "" : " " + show(out.stiffness, "N/mm"));
    out.label = c.value("claim", (cell_name.empty() ? "" : cell_name + ": ") + r.def->title);
    if (r.def->test == ClaimTest::only_family) {
      t = si(field(c, "at_least", r.where), r.where + ".at_least");
      for (const auto& f : field(c, "family", r.where)) family.insert(f.get<std::string>());
    }
  }

  void add(const json& run) {
    if (failed) return;
    try {
      if (r.def->test == ClaimTest::only_family) add_to_family(run);
      else add_to_cell(run);
    } catch (...) {
      failed = std::current_exception();
    }
  }

  // §IX: the stabilizers that display >= t on both measures, stably, per hand.
  void add_to_family(const json& run) {
    if (run.value("scene", "") != b->scene.name || run.contains("error") || !run["desired_stiffness"].is_number() ||
        run["desired_stiffness"].get<double>() < t * (1 - 1e-9))
      return;
    const auto hand = hand_of(run);
    const bool first_hand = hands.empty();
    auto& d = hands[hand];
    // Ordered by (operator sample, seed): the smallest is the scene's own hand.
    if (first_hand || hand < own_hand) {
      own_hand = hand;
      own_names.clear();
    }
    // A relative 1e-6 for rounding: a 3 N/mm spring measures 2999.9999999999995 N/m.
    const double at_least = t * (1 - 1e-6);
    if (run.value("stable", false) && within_limits(run) && number(run, "first_touch_rate_hardness") >= at_least &&
        number(run, "displayed_stiffness") >= at_least) {
      const std::string s = run["stabilizer"].get<std::string>();
      (family.count(s) ? d.inside : d.outside) = true;
      if (hand == own_hand) own_names.insert(s);
    }
  }

  void add_to_cell(const json& run) {
    if (!in_cell(run, b->scene.name, out.stabilizer, out.stiffness, from_scene)) return;
    if (!first) {
      first = run;
      if (r.def->test == ClaimTest::ranked) {
        key = r.metric.rfind("objects.", 0) == 0 ? r.metric.substr(8) : r.metric;
        weber = out.row.value("weber_fraction", kStiffnessWeberFraction);
      }
    }
    ++out.runs;
    // The scene's own hand among the cell's runs: operator sample 0, its first seed.
    if (run.value("operator_sample", 0) == 0 &&
        (!own || run["seed"].get<std::uint64_t>() < (*own)["seed"].get<std::uint64_t>()))
      own = run;
    switch (r.def->test) {
      case ClaimTest::stable:
      case ClaimTest::unstable:
        out.holds += holds_stability(run);
        break;
      case ClaimTest::ranked:
        out.holds += ranking(run, key, weber).told_apart;
        break;
      default:
        out.holds += meets(r, number(run, r.metric));
        break;
    }
  }

  bool holds_stability(const json& run) const {
    return r.def->test == ClaimTest::stable ? run.value("stable", false) && within_limits(run)
                                            : !run.value("stable", false);
  }

  ClaimResult result() const {
    if (failed) std::rethrow_exception(failed);
    ClaimResult res = out;
    if (r.def->test == ClaimTest::only_family) {
      finish_family(res);
      if (!res.found) res.measured = "(not run)";
      return res;
    }
    res.found = res.runs > 0;
    if (!res.found) {
      res.measured = "(not run)";
      return res;
    }
    const json& mine = own ? *own : *first;
    switch (r.def->test) {
      case ClaimTest::stable:
      case ClaimTest::unstable:
        res.agrees = holds_stability(mine);
        res.score = res.agrees ? 0.0 : -1.0;
        res.measured = stability_text(mine);
        res.detail = mine.value("stability_reason", "");
        break;
      case ClaimTest::ranked: {
        const Ranking own_ranking = ranking(mine, key, weber);
        res.agrees = own_ranking.told_apart;
        res.score = std::isnan(own_ranking.smallest_step) ? -std::numeric_limits<double>::infinity()
                                                          : own_ranking.smallest_step - (1.0 + weber);
        res.measured = ranking_text(own_ranking, r.unit, weber);
        for (double v : own_ranking.values) res.detail += (res.detail.empty() ? "" : " < ") + show(v, r.unit);
        break;
      }
      default: {
        const double value = number(mine, r.metric);
        res.agrees = meets(r, value);
        res.score = margin(r, value);
        res.measured = r.metric == "cycles_to_converge" && std::isnan(value) ? "never" : show(value, r.unit);
        if (mine.contains("null_reasons") && mine["null_reasons"].contains(r.metric))
          res.detail = mine["null_reasons"][r.metric].get<std::string>();
        break;
      }
    }
    return res;
  }

  void finish_family(ClaimResult& res) const {
    res.found = !hands.empty();
    if (!res.found) return;
    const auto holds = [](const Displays& d) { return (d.inside || d.outside) && !d.outside; };
    for (const auto& [hand, d] : hands) {
      ++res.runs;
      res.holds += holds(d);
    }
    res.agrees = holds(hands.begin()->second);
    // Closer to holding: fewer stabilizers outside the family display it, and some in it do.
    const auto& d = own_names;
    res.score =
        -static_cast<double>(std::count_if(d.begin(), d.end(), [&](const std::string& s) { return !family.count(s); })) -
        (std::any_of(d.begin(), d.end(), [&](const std::string& s) { return family.count(s) > 0; }) ? 0.0 : 1.0);
    std::string names;
    for (const auto& s : d) names += (names.empty() ? "" : ", ") + s;
    res.measured = names.empty() ? "none displays" : names;
    res.detail = "stably displaying first-touch H_R and k_d >= " + show(t, "N/mm") + " (the scene's own hand): " +
                 (names.empty() ? "none" : names);
  }
};

ClaimCheck::ClaimCheck(const std::vector<BenchScene>& scenes) {
  for (const auto& b : scenes)
    for (std::size_t i = 0; i < b.claims.size(); ++i) rows_.push_back(std::make_unique<RowCheck>(b, b.claims[i], i));
}
ClaimCheck::~ClaimCheck() = default;
ClaimCheck::ClaimCheck(ClaimCheck&&) noexcept = default;
ClaimCheck& ClaimCheck::operator=(ClaimCheck&&) noexcept = default;

void ClaimCheck::add(const nlohmann::json& run) {
  for (auto& row : rows_) row->add(run);
}

std::vector<ClaimResult> ClaimCheck::results() const {
  std::vector<ClaimResult> out;
  for (const auto& row : rows_) out.push_back(row->result());
  return out;
}

std::vector<ClaimResult> check_claims(const std::vector<BenchScene>& scenes, const nlohmann::json& report) {
  ClaimCheck check(scenes);
  for (const auto& run : report["runs"]) check.add(run);
  return check.results();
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
