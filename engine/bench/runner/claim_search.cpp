#include "haptic/bench/runner/claim_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <random>
#include <numeric>
#include <set>

#include "haptic/bench/report/plots.hpp"
#include "haptic/bench/report/progress_bar.hpp"
#include "haptic/bench/report/report.hpp"
#include "haptic/bench/runner/parallel_for.hpp"
#include "haptic/bench/statistics.hpp"
#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic::bench {
namespace {

using nlohmann::json;

// A Latin hypercube of n points in [0, 1)^dims: each parameter's range cut
// into n strata, one point in each, the strata paired at random. Every
// parameter is covered evenly whatever n (a Halton sequence in ten
// dimensions puts its first points on the diagonal). Deterministic: the
// draws and the shuffle are this file's, not the standard library's.
std::vector<std::vector<double>> latin_hypercube(std::size_t n, std::size_t dims, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + 0x5eed);
  const auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<std::vector<double>> u(n, std::vector<double>(dims));
  for (std::size_t k = 0; k < dims; ++k) {
    std::vector<std::size_t> strata(n);
    std::iota(strata.begin(), strata.end(), 0);
    for (std::size_t i = n; i > 1; --i) std::swap(strata[i - 1], strata[static_cast<std::size_t>(unit() * double(i))]);
    for (std::size_t i = 0; i < n; ++i) u[i][k] = (static_cast<double>(strata[i]) + unit()) / static_cast<double>(n);
  }
  return u;
}

double quantity(const json& v, const std::string& unit, const std::string& where) {
  try {
    return to_si(v, unit.empty() ? "1" : unit, where);
  } catch (const UnitError& e) {
    throw Error(e.what());
  }
}

// "0.12 kg": overrides carry their unit, as a user's --set does.
std::string assignment(const std::string& path, const SearchParameter& p, double v) {
  char b[64];
  if (p.integer) std::snprintf(b, sizeof b, "%lld", static_cast<long long>(std::llround(v)));
  else std::snprintf(b, sizeof b, "%.17g%s%s", v, p.unit.empty() ? "" : " ", p.unit.c_str());
  return path + "=" + b;
}

std::vector<std::string> point_overrides(const SearchSpace& space, const std::vector<double>& values) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < space.parameters.size(); ++k)
    for (const auto& path : space.parameters[k].paths) out.push_back(assignment(path, space.parameters[k], values[k]));
  return out;
}

// Ranks, ties averaged.
std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j);
    i = j + 1;
  }
  return r;
}

// Spearman's rho; NaN when either side is constant.
double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  const auto rx = ranks(x), ry = ranks(y);
  const double mx = std::accumulate(rx.begin(), rx.end(), 0.0) / static_cast<double>(rx.size());
  const double my = std::accumulate(ry.begin(), ry.end(), 0.0) / static_cast<double>(ry.size());
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : kNaN;
}

// A parameter's unit as a person reads it (mm/s, mm; others as written) and the
// factor from SI to it.
std::pair<std::string, double> display_unit(const SearchParameter& p) {
  if (p.unit == "m/s") return {"mm/s", 1e3};
  if (p.unit == "m") return {"mm", 1e3};
  return {p.unit, 1.0};
}

std::string shown(double v, const SearchParameter& p) {
  char b[64];
  if (p.integer) {
    std::snprintf(b, sizeof b, "%lld", static_cast<long long>(std::llround(v)));
    return b;
  }
  const auto [unit, scale] = display_unit(p);
  std::snprintf(b, sizeof b, "%.3g%s%s", v * scale, unit.empty() ? "" : " ", unit.c_str());
  return b;
}

// The runs one point needs: every claim's cell.
std::vector<RunSpec> cells_for(const BenchScene& b, const std::vector<ClaimResult>& claims) {
  std::set<std::pair<std::string, double>> cells;  // (label, K; NaN = the scene's)
  std::vector<std::string> labels;
  if (b.bench.contains("stabilizers")) labels = b.bench["stabilizers"].get<std::vector<std::string>>();
  std::vector<double> stiffness;
  if (b.bench.contains("stiffness")) stiffness = stiffness_list_from_json(b.bench["stiffness"], b.file.string());
  for (const auto& c : claims) {
    if (c.definition->test == ClaimTest::only_family) {
      const json& least = c.row.at("at_least");
      const double t = least.is_number() ? least.get<double>() : parse_quantity(least.get<std::string>()).si;
      for (const auto& l : labels)
        for (double k : stiffness)
          if (k >= t * (1 - 1e-9)) cells.insert({l, k});
    } else {
      cells.insert({c.stabilizer, c.stiffness});
    }
  }
  std::vector<RunSpec> runs;
  for (const auto& [label, k] : cells) runs.push_back(RunSpec{runs.size(), 0, label, k, 0, 0});
  return runs;
}

}  // namespace

double SearchParameter::at(double u) const {
  const double v = log ? std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo))) : lo + u * (hi - lo);
  return integer ? std::floor(lo + u * (hi - lo + 1)) : v;
}

SearchSpace search_space(const BenchScene& b) {
  const std::string where = b.file.generic_string() + ": _search";
  const json& doc = b.scene.resolved;
  if (!doc.contains("_search") || !doc["_search"].is_object())
    throw Error(where + ": the scene has no \"_search\" section (the operator parameters to search; "
                "docs/claims.md, \"Where each claim holds\")");
  const json& s = doc["_search"];
  SearchSpace space;
  space.points = s.value("points", 64);
  if (s.contains("overrides")) space.overrides = s["overrides"].get<std::vector<std::string>>();
  if (!s.contains("parameters") || !s["parameters"].is_array() || s["parameters"].empty())
    throw Error(where + ".parameters: expected a non-empty array of {name, paths, unit, range}");
  for (std::size_t i = 0; i < s["parameters"].size(); ++i) {
    const json& p = s["parameters"][i];
    const std::string at = where + ".parameters." + std::to_string(i);
    SearchParameter q;
    q.name = p.value("name", "parameter " + std::to_string(i));
    q.unit = p.value("unit", "");
    if (!p.contains("paths") || !p["paths"].is_array() || p["paths"].empty())
      throw Error(at + ".paths: expected the scene paths the value is set at");
    q.paths = p["paths"].get<std::vector<std::string>>();
    if (!p.contains("range") || !p["range"].is_array() || p["range"].size() != 2)
      throw Error(at + ".range: expected [low, high]");
    q.lo = quantity(p["range"][0], q.unit, at + ".range.0");
    q.hi = quantity(p["range"][1], q.unit, at + ".range.1");
    q.log = p.value("log", false);
    q.integer = p.value("integer", false);
    if (!(q.hi > q.lo) || (q.log && !(q.lo > 0)))
      throw Error(at + ".range: expected low < high (and low > 0 for a log range)");
    space.parameters.push_back(std::move(q));
  }
  return space;
}

std::vector<ClaimRegion> search_claims(const BenchScene& b, const std::filesystem::path& file,
                                       PluginRegistry& registry, const SearchOptions& o) {
  const SearchSpace space = search_space(b);
  const std::size_t n = static_cast<std::size_t>(o.points > 0 ? o.points : space.points);
  const std::size_t dims = space.parameters.size();
  const nlohmann::json settings = b.bench.value("settings", nlohmann::json::object());

  // The claims at the scene's own hand, which also say which cells a point needs.
  const auto base_claims = [&] {
    BenchScene base = load_bench_scene(file, o.overrides);
    SceneMatrix m;
    m.settings = settings;
    const auto runs = cells_for(base, check_claims({base}, json{{"runs", json::array()}}));
    RunnerOptions ro;
    ro.jobs = o.jobs;
    auto records = run_matrix({base}, {m}, runs, registry, ro);
    return check_claims({base}, json{{"runs", std::move(records)}});
  }();

  std::vector<ClaimRegion> regions(base_claims.size());
  for (std::size_t c = 0; c < regions.size(); ++c) {
    regions[c].claim = base_claims[c];
    regions[c].points = n;
    regions[c].values.assign(n, std::vector<double>(dims));
    regions[c].score.assign(n, -std::numeric_limits<double>::infinity());
    regions[c].holds.assign(n, false);
  }
  std::vector<std::vector<double>> values = latin_hypercube(n, dims, b.scene.seed);
  for (auto& point : values)
    for (std::size_t k = 0; k < dims; ++k) point[k] = space.parameters[k].at(point[k]);
  // Every point's scene is loaded first: a path the scene format refuses fails before anything runs.
  std::vector<BenchScene> scenes;
  for (std::size_t i = 0; i < n; ++i) {
    auto ov = o.overrides;
    ov.insert(ov.end(), space.overrides.begin(), space.overrides.end());
    for (auto& a : point_overrides(space, values[i])) ov.push_back(std::move(a));
    scenes.push_back(load_bench_scene(file, ov));
  }
  const auto runs = cells_for(b, base_claims);
  ProgressBar progress(n, "claims", o.progress);
  std::mutex mutex;
  parallel_for(n, o.jobs, [&](std::size_t i) {
    SceneMatrix m;
    m.settings = settings;
    RunnerOptions ro;  // one thread per point: the points run in parallel
    auto records = run_matrix({scenes[i]}, {m}, runs, registry, ro);
    const auto claims = check_claims({scenes[i]}, json{{"runs", std::move(records)}});
    std::lock_guard lock(mutex);
    for (std::size_t c = 0; c < claims.size(); ++c) {
      regions[c].values[i] = values[i];
      regions[c].score[i] = claims[c].score;
      regions[c].holds[i] = claims[c].found && claims[c].agrees;
    }
    progress.advance();
  });
  progress.finish();

  for (auto& r : regions) {
    r.holding = static_cast<std::size_t>(std::count(r.holds.begin(), r.holds.end(), true));
    r.region_lo.assign(dims, kNaN);
    r.region_hi.assign(dims, kNaN);
    r.correlation.assign(dims, kNaN);
    std::vector<double> finite_score(n);
    const double floor = [&] {
      double f = 0;
      for (double s : r.score)
        if (std::isfinite(s)) f = std::min(f, s);
      return f - 1.0;
    }();
    for (std::size_t i = 0; i < n; ++i) finite_score[i] = std::isfinite(r.score[i]) ? r.score[i] : floor;
    for (std::size_t k = 0; k < dims; ++k) {
      std::vector<double> x(n), held;
      for (std::size_t i = 0; i < n; ++i) {
        x[i] = r.values[i][k];
        if (r.holds[i]) held.push_back(x[i]);
      }
      if (!held.empty()) {
        r.region_lo[k] = *std::min_element(held.begin(), held.end());
        r.region_hi[k] = *std::max_element(held.begin(), held.end());
      }
      r.correlation[k] = spearman(x, finite_score);
    }
    std::vector<std::size_t> order(dims);
    std::iota(order.begin(), order.end(), 0);
    const auto strength = [&](std::size_t k) { return std::isnan(r.correlation[k]) ? -1.0 : std::abs(r.correlation[k]); };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return strength(a) > strength(b); });
    if (dims > 0 && strength(order[0]) >= 0) r.strongest = static_cast<int>(order[0]);
    if (dims > 1 && strength(order[1]) >= 0) r.second = static_cast<int>(order[1]);
    const auto best = std::max_element(finite_score.begin(), finite_score.end());
    if (best != finite_score.end() && std::isfinite(r.score[static_cast<std::size_t>(best - finite_score.begin())]))
      r.favourable = static_cast<int>(best - finite_score.begin());
  }
  return regions;
}

std::string region_text(const ClaimRegion& r, const SearchSpace& space) {
  char head[160];
  const auto ci = wilson_interval(r.holding, r.points);
  std::snprintf(head, sizeof head, "holds at %zu of %zu points (%.0f %% [%.0f-%.0f])", r.holding, r.points,
                100.0 * static_cast<double>(r.holding) / static_cast<double>(std::max<std::size_t>(r.points, 1)),
                100 * ci.first, 100 * ci.second);
  std::string out = head;
  if (r.holding == 0) {
    out += ": no operator in the searched space makes it hold";
  } else if (r.holding == r.points) {
    out += ": everywhere in the searched space";
    return out;
  } else {
    out += ", where";
    for (int k : {r.strongest, r.second}) {
      if (k < 0) continue;
      const auto& p = space.parameters[static_cast<std::size_t>(k)];
      out += " " + p.name + " " + shown(r.region_lo[static_cast<std::size_t>(k)], p) + " to " +
             shown(r.region_hi[static_cast<std::size_t>(k)], p) + (k == r.strongest && r.second >= 0 ? "," : "");
    }
  }
  if (r.strongest >= 0) {
    char rho[96];
    std::snprintf(rho, sizeof rho, "; its margin follows %s most (rho %+.2f)",
                  space.parameters[static_cast<std::size_t>(r.strongest)].name.c_str(),
                  r.correlation[static_cast<std::size_t>(r.strongest)]);
    out += rho;
  }
  if (r.favourable >= 0) {
    out += "; most favourable:";
    const auto& v = r.values[static_cast<std::size_t>(r.favourable)];
    for (std::size_t k = 0; k < space.parameters.size(); ++k)
      out += (k ? ", " : " ") + space.parameters[k].name + " " + shown(v[k], space.parameters[k]);
  }
  return out;
}

nlohmann::json regions_json(const std::vector<ClaimRegion>& regions, const SearchSpace& space) {
  json out = json::array();
  for (const auto& r : regions) {
    json region = json::object(), corr = json::object(), fav = nullptr;
    for (std::size_t k = 0; k < space.parameters.size(); ++k) {
      const auto& name = space.parameters[k].name;
      region[name] = {number_or_null(r.region_lo[k]), number_or_null(r.region_hi[k])};
      corr[name] = number_or_null(r.correlation[k]);
    }
    if (r.favourable >= 0) {
      fav = json::object();
      for (std::size_t k = 0; k < space.parameters.size(); ++k)
        fav[space.parameters[k].name] = r.values[static_cast<std::size_t>(r.favourable)][k];
    }
    json strongest = json::array();
    for (int k : {r.strongest, r.second})
      if (k >= 0) strongest.push_back(space.parameters[static_cast<std::size_t>(k)].name);
    out.push_back({{"label", r.claim.label}, {"definition", r.claim.definition->id}, {"row", r.claim.row_index},
                   {"agrees", r.claim.agrees}, {"points", r.points}, {"holding", r.holding}, {"region", region},
                   {"correlation", corr}, {"strongest", strongest}, {"favourable", fav}});
  }
  return {{"claims", out}};
}

std::vector<std::filesystem::path> write_favourable_scenes(const std::vector<ClaimRegion>& regions,
                                                           const BenchScene& b, const std::filesystem::path& file,
                                                           const SearchSpace& space, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> out;
  for (const auto& r : regions) {
    if (r.holding == 0 || r.favourable < 0) continue;
    const auto& v = r.values[static_cast<std::size_t>(r.favourable)];
    // The scene file itself, with the point's overrides applied: profiles stay named.
    json doc = read_json_document(file, "scene file");
    for (const auto& a : space.overrides) apply_override(doc, a, file.string());
    for (const auto& a : point_overrides(space, v)) apply_override(doc, a, file.string());
    const json& row = r.claim.row;
    doc["name"] = b.scene.name + "_" + r.claim.definition->id + "_" + std::to_string(r.claim.row_index);
    doc["description"] = "The most favourable hand of `haptic claims search " + file.filename().string() +
                         "` for the claim \"" + r.claim.label + "\" (docs/claims.md). Generated; do not edit.";
    doc["_claims"] = json::array({row});
    json bench = {{"settings", b.bench.value("settings", json::object())}};
    if (!r.claim.stabilizer.empty()) bench["stabilizers"] = {r.claim.stabilizer};
    else bench["stabilizers"] = b.bench.value("stabilizers", json::array());
    if (row.contains("stiffness")) bench["stiffness"] = json::array({row["stiffness"]});
    else bench["stiffness"] = b.bench.value("stiffness", json::array());
    doc["_bench"] = bench;
    doc.erase("_search");
    const auto path = dir / (doc["name"].get<std::string>() + ".json");
    std::ofstream(path) << doc.dump(2) << "\n";
    out.push_back(path);
  }
  return out;
}

std::vector<std::filesystem::path> draw_region_maps(const std::vector<ClaimRegion>& regions, const SearchSpace& space,
                                                    const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> out;
  for (const auto& r : regions) {
    if (r.strongest < 0 || r.second < 0) continue;
    const auto& px = space.parameters[static_cast<std::size_t>(r.strongest)];
    const auto& py = space.parameters[static_cast<std::size_t>(r.second)];
    const auto ux = display_unit(px), uy = display_unit(py);
    const std::string stem = r.claim.scene + "_claim" + std::to_string(r.claim.row_index);
    const auto data = dir / (stem + ".dat");
    {
      std::ofstream d(data);
      d << "# x y holds (in the axes' units)\n";
      for (std::size_t i = 0; i < r.points; ++i)
        d << r.values[i][static_cast<std::size_t>(r.strongest)] * ux.second << " "
          << r.values[i][static_cast<std::size_t>(r.second)] * uy.second << " " << (r.holds[i] ? 1 : 0) << "\n";
    }
    const auto png = dir / (stem + ".png");
    const auto script = dir / (stem + ".gp");
    std::ofstream g(script);
    g << "set terminal pngcairo size 640,480 noenhanced\nset output '" << png.string() << "'\n"
      << "set title '" << r.claim.label << ": holds at " << r.holding << " of " << r.points << " hands'\n"
      << "set xlabel '" << px.name << (ux.first.empty() ? "" : " [" + ux.first + "]") << "'\n"
      << "set ylabel '" << py.name << (uy.first.empty() ? "" : " [" + uy.first + "]") << "'\n"
      << (px.log ? "set logscale x\n" : "") << (py.log ? "set logscale y\n" : "") << "set key outside right\n"
      << "plot '" << data.string() << "' using 1:($3 > 0.5 ? $2 : 1/0) with points pt 7 ps 1.2 lc rgb '#1a9850' "
      << "title 'holds', '' using 1:($3 < 0.5 ? $2 : 1/0) with points pt 6 ps 1.2 lc rgb '#d73027' title 'does not'\n";
    g.close();
    run_gnuplot(script);
    out.push_back(png);
  }
  return out;
}

}  // namespace haptic::bench
