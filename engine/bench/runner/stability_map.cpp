#include "haptic/bench/runner/stability_map.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/runner/parallel_for.hpp"
#include "haptic/bench/report/plots.hpp"
#include "haptic/bench/report/progress_bar.hpp"
#include "haptic/bench/report/slice_merge.hpp"
#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic::bench {

MapAxis parse_map_axis(const std::string& text, const std::string& option) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error(option + ": expected PATH=LO:HI[:N], found \"" + text + "\"");
  MapAxis a;
  a.path = text.substr(0, eq);
  std::vector<std::string> parts;
  std::stringstream in(text.substr(eq + 1));
  for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
  if (parts.size() < 2 || parts.size() > 3)
    throw Error(option + " " + text + ": expected LO:HI or LO:HI:N after the path");
  // Each part: a number and the unit after it ("" when bare).
  auto [lo_number, lo_unit] = split_written_quantity(parts[0]);
  auto [hi_number, hi_unit] = split_written_quantity(parts[1]);
  int n = 8;
  try {
    if (parts.size() == 3) {
      const auto [count, end_unit] = split_written_quantity(parts[2]);
      std::size_t used = 0;
      n = std::stoi(count, &used);
      if (used != count.size() || count.empty()) throw std::invalid_argument("N is not a whole number");
      if (!end_unit.empty() && hi_unit.empty()) hi_unit = end_unit;
    }
    // A unit written at one end is the other's too ("0.5 N/mm:20", "0.5:20 N/mm").
    if (lo_unit.empty()) lo_unit = hi_unit;
    if (hi_unit.empty()) hi_unit = lo_unit;
    if (parse_dimension(lo_unit) != parse_dimension(hi_unit))
      throw Error(option + " " + text + ": " + lo_number + " " + lo_unit + " and " + hi_number + " " + hi_unit +
                  " are not the same kind of quantity");
    a.unit = hi_unit.empty() ? lo_unit : hi_unit;
    const auto value = [](const std::string& number, const std::string& unit) {
      return parse_quantity(unit.empty() ? number : number + " " + unit).si;
    };
    const double lo = value(lo_number, lo_unit), hi = value(hi_number, hi_unit);
    if (!(hi > lo) || n < 2 || n > 100)
      throw Error(option + " " + text + ": need LO < HI and 2 <= N <= 100");
    const bool log = lo > 0 && hi / lo >= 10;
    for (int i = 0; i < n; ++i) {
      const double f = static_cast<double>(i) / (n - 1);
      a.values.push_back(log ? lo * std::pow(hi / lo, f) : lo + f * (hi - lo));
    }
  } catch (const UnitError& e) {
    throw Error(option + " " + text + ": " + e.what());
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(option + " " + text + ": " + e.what());
  }
  return a;
}

double axis_scale(const MapAxis& axis) {
  return axis.unit.empty() ? 1.0 : parse_quantity("1 " + axis.unit).si;
}

namespace {
std::string assignment(const MapAxis& a, double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return a.path + "=" + b;
}
}  // namespace

nlohmann::json stability_map(const std::filesystem::path& file, const MapAxis& x, const MapAxis& y,
                             PluginRegistry& registry, const MapOptions& o) {
  SharedRegistry shared{registry, {}};
  struct Point {
    std::size_t stabilizer, ix, iy, index;  // index: in the whole grid
  };
  std::vector<Point> points;
  std::vector<bool> row_needed(y.values.size(), false);
  for (std::size_t s = 0; s < o.stabilizers.size(); ++s)
    for (std::size_t j = 0; j < y.values.size(); ++j)
      if (!o.shard || in_shard(s * y.values.size() + j, *o.shard)) {
        row_needed[j] = true;
        for (std::size_t i = 0; i < x.values.size(); ++i)
          points.push_back({s, i, j, (s * y.values.size() + j) * x.values.size() + i});
      }
  // Every grid point's scene (of this slice's rows) is loaded up front, so
  // that a path the scene format refuses fails before anything runs, with
  // the loader's message.
  std::vector<std::optional<Scene>> scenes(y.values.size() * x.values.size());
  for (std::size_t j = 0; j < y.values.size(); ++j)
    for (std::size_t i = 0; i < x.values.size() && row_needed[j]; ++i) {
      auto ov = o.overrides;
      ov.push_back(assignment(x, x.values[i]));
      ov.push_back(assignment(y, y.values[j]));
      scenes[j * x.values.size() + i] = load_scene(file, ov);
    }
  std::vector<nlohmann::json> out(points.size());
  ProgressBar progress(points.size(), "map", o.progress);
  parallel_for(points.size(), o.jobs, [&](std::size_t k) {
      const Point& p = points[k];
      const std::string& label = o.stabilizers[p.stabilizer];
      nlohmann::json rec = {{"stabilizer", label}, {"x", x.values[p.ix]}, {"y", y.values[p.iy]}};
      try {
        const Scene& base = *scenes[p.iy * x.values.size() + p.ix];
        const RunSpec spec{p.index, 0, label, std::nan(""), 0, 0};
        MetricsOptions reads;
        reads.verdict_and_stiffness_only = true;
        const RunOutcome r = simulate(scene_for_run(base, spec, o.settings, shared), shared, false, reads, o.duration_s);
        rec["stable"] = r.metrics.stable;
        rec["instability"] = to_string(r.metrics.instability);
        rec["felt_vibration"] = number_or_null(r.metrics.felt_vibration);
        rec["displayed_stiffness"] = number_or_null(r.metrics.displayed_stiffness);
        rec["reason"] = r.metrics.stability_reason;
      } catch (const std::exception& e) {
        rec["error"] = e.what();
      }
      out[k] = rec;
      progress.advance();
  });
  progress.finish();
  // Nothing ran at all (an operator or stabilizer key the plugin refuses):
  // that is the user's error, not a map.
  bool any = false;
  for (const auto& r : out) any = any || !r.contains("error");
  if (!any && !out.empty()) throw Error("map: " + out.front()["error"].get<std::string>());
  nlohmann::json request = {{"scene", file.generic_string()},
                            {"x", {{"path", x.path}, {"values", x.values}, {"unit", x.unit}}},
                            {"y", {{"path", y.path}, {"values", y.values}, {"unit", y.unit}}},
                            {"stabilizers", o.stabilizers},
                            {"overrides", o.overrides},
                            {"duration", o.duration_s > 0 ? nlohmann::json(o.duration_s) : nlohmann::json("scene")}};
  if (o.shard) request["shard"] = std::to_string(o.shard->index) + "/" + std::to_string(o.shard->count);
  return {{"map", request}, {"points", out}};
}

nlohmann::json merge_maps(const std::vector<nlohmann::json>& slices, const std::vector<std::string>& files) {
  // Points are stabilizer-major, then y, then x; a unit is a row (one stabilizer at one y).
  const auto layout = [](const nlohmann::json& request) {
    const auto list = [](const nlohmann::json& where, const char* key, const char* name) -> const nlohmann::json& {
      if (!where.is_object() || !where.contains(key) || !where[key].is_array())
        throw Error(std::string("no ") + name + " list");
      return where[key];
    };
    static const nlohmann::json no_axis;
    const nlohmann::json& stabilizers = list(request, "stabilizers", "map.stabilizers");
    const nlohmann::json& xs = list(request.contains("x") ? request["x"] : no_axis, "values", "map.x.values");
    const nlohmann::json& ys = list(request.contains("y") ? request["y"] : no_axis, "values", "map.y.values");
    SliceLayout l;
    l.units = stabilizers.size() * ys.size();
    l.per_unit = xs.size();
    l.misplaced = [&stabilizers, &xs, &ys](std::size_t at, const nlohmann::json& point) {
      const nlohmann::json& stabilizer = stabilizers[at / (xs.size() * ys.size())];
      const nlohmann::json& x = xs[at % xs.size()];
      const nlohmann::json& y = ys[(at / xs.size()) % ys.size()];
      const bool fits = point.is_object() && point.value("stabilizer", nlohmann::json()) == stabilizer &&
                        point.value("x", nlohmann::json()) == x && point.value("y", nlohmann::json()) == y;
      return fits ? std::string() : "the " + stabilizer.dump() + " point at x = " + x.dump() + ", y = " + y.dump();
    };
    return l;
  };
  return merge_slice_files(slices, files, {"map merge", "map", "points", "point", "map request"}, layout);
}

std::vector<std::filesystem::path> map_plots(const nlohmann::json& map, const std::filesystem::path& dir,
                                             const std::vector<std::string>& formats) {
  namespace fs = std::filesystem;
  fs::create_directories(dir / "data");
  static const char* kinds[] = {"none", "bouncing", "growing", "limit_cycle", "force_chatter", "fault"};
  const auto code = [&](const nlohmann::json& p) {
    if (p.contains("error")) return 6;
    for (int k = 0; k < 6; ++k)
      if (p.value("instability", "") == kinds[k]) return k;
    return 6;
  };
  const auto& m = map["map"];
  // The axes in the units they were written in ("N/mm"), not in SI.
  const auto axis_of = [](const nlohmann::json& a) {
    MapAxis axis{a["path"].get<std::string>(), a["values"].get<std::vector<double>>(), a.value("unit", "")};
    return axis;
  };
  const MapAxis xa = axis_of(m["x"]), ya = axis_of(m["y"]);
  const auto label = [](const MapAxis& a) { return a.path + (a.unit.empty() ? "" : " [" + a.unit + "]"); };
  std::vector<fs::path> made;
  for (const auto& label_json : m["stabilizers"]) {
    const std::string stab = label_json.get<std::string>();
    std::string stem = "map_" + stab;
    const fs::path data = dir / "data" / (stem + ".dat");
    {
      std::ofstream d(data);
      // Grid indices, not values: the image needs a regular grid and an axis may be log-spaced.
      d << "# i j code (0 stable, 1 bouncing, 2 growing, 3 limit cycle, 4 force chatter, 5 fault, 6 error) x y (SI)\n";
      const auto index_of = [](const nlohmann::json& values, double v) {
        for (std::size_t i = 0; i < values.size(); ++i)
          if (values[i].get<double>() == v) return i;
        return std::size_t{0};
      };
      double last_y = std::nan("");
      for (const auto& p : map["points"]) {
        if (p["stabilizer"] != stab) continue;
        if (!std::isnan(last_y) && p["y"].get<double>() != last_y) d << "\n";
        last_y = p["y"].get<double>();
        d << index_of(m["x"]["values"], p["x"].get<double>()) << " " << index_of(m["y"]["values"], p["y"].get<double>())
          << " " << code(p) << " " << p["x"].get<double>() << " " << p["y"].get<double>() << "\n";
      }
    }
    for (const auto& format : formats) {
      const fs::path script = dir / "data" / (stem + "_" + format + ".gp");
      const fs::path out = dir / (stem + "." + format);
      std::ofstream s(script);
      const auto tics = [&](const char* axis, const MapAxis& a) {
        const double scale = axis_scale(a);
        std::string t = std::string("set ") + axis + "tics (";
        for (std::size_t i = 0; i < a.values.size(); ++i) {
          char b[48];
          std::snprintf(b, sizeof b, "%s'%.3g' %zu", i ? ", " : "", a.values[i] / scale, i);
          t += b;
        }
        return t + ")\n";
      };
      s << gnuplot_terminal(format, 1000, 700, 11) << "set output '" << out.string() << "'\n"
        << "set title 'Stability map: " << stab << " on " << m["scene"].get<std::string>() << "'\n"
        << "set xlabel '" << label(xa) << "'\nset ylabel '" << label(ya) << "'\n" << tics("x", xa) << tics("y", ya)
        << "set xrange [-0.5:" << xa.values.size() - 0.5 << "]\nset yrange [-0.5:" << ya.values.size() - 0.5
        << "]\nset rmargin 18\n"
        << "set cbrange [-0.5:6.5]\nset palette maxcolors 7 defined (0 '#2e7d32', 1 '#f9a825', 2 '#c62828', "
           "3 '#6a1b9a', 4 '#1565c0', 5 '#424242', 6 '#9e9e9e')\n"
        << "set cbtics ('stable' 0, 'bouncing' 1, 'growing' 2, 'limit cycle' 3, 'force chatter' 4, 'fault' 5, "
           "'error' 6)\nset view map\nunset key\n"
        << "plot '" << data.string() << "' using 1:2:3 with image\n";
      s.close();
      run_gnuplot(script);
      if (format == "svg") strip_empty_groups(out);
      made.push_back(out);
    }
  }
  return made;
}

}  // namespace haptic::bench
