#include "haptic/bench/runner/stability_map.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/runner/parallel_for.hpp"
#include "haptic/bench/report/plots.hpp"
#include "haptic/bench/report/progress_bar.hpp"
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
  double lo = 0, hi = 0;
  int n = 8;
  try {
    lo = parse_quantity(parts[0]).si;
    hi = parse_quantity(parts[1]).si;
    if (parts.size() == 3) {
      std::size_t used = 0;
      n = std::stoi(parts[2], &used);
      if (used != parts[2].size()) throw std::invalid_argument("junk");
    }
  } catch (const std::exception& e) {
    throw Error(option + " " + text + ": " + e.what());
  }
  if (!(hi > lo) || n < 2 || n > 100)
    throw Error(option + " " + text + ": need LO < HI and 2 <= N <= 100");
  const bool log = lo > 0 && hi / lo >= 10;
  for (int i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / (n - 1);
    a.values.push_back(log ? lo * std::pow(hi / lo, f) : lo + f * (hi - lo));
  }
  return a;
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
    std::size_t stabilizer, ix, iy;
  };
  std::vector<Point> points;
  for (std::size_t s = 0; s < o.stabilizers.size(); ++s)
    for (std::size_t j = 0; j < y.values.size(); ++j)
      for (std::size_t i = 0; i < x.values.size(); ++i) points.push_back({s, i, j});
  // Every grid point's scene is loaded up front, so that a path the scene
  // format refuses fails before anything runs, with the loader's message.
  std::vector<Scene> scenes;
  for (std::size_t j = 0; j < y.values.size(); ++j)
    for (std::size_t i = 0; i < x.values.size(); ++i) {
      auto ov = o.overrides;
      ov.push_back(assignment(x, x.values[i]));
      ov.push_back(assignment(y, y.values[j]));
      scenes.push_back(load_scene(file, ov));
    }
  std::vector<nlohmann::json> out(points.size());
  ProgressBar progress(points.size(), "map", o.progress);
  parallel_for(points.size(), o.jobs, [&](std::size_t k) {
      const Point& p = points[k];
      const std::string& label = o.stabilizers[p.stabilizer];
      nlohmann::json rec = {{"stabilizer", label}, {"x", x.values[p.ix]}, {"y", y.values[p.iy]}};
      try {
        const Scene& base = scenes[p.iy * x.values.size() + p.ix];
        const RunSpec spec{k, 0, label, std::nan(""), 0, 0};
        const RunOutcome r = simulate(scene_for_run(base, spec, o.settings, shared), shared, false, {}, o.duration_s);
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
  return {{"map",
           {{"scene", file.generic_string()},
            {"x", {{"path", x.path}, {"values", x.values}}},
            {"y", {{"path", y.path}, {"values", y.values}}},
            {"stabilizers", o.stabilizers},
            {"overrides", o.overrides}}},
          {"points", out}};
}

std::vector<std::filesystem::path> map_plots(const nlohmann::json& map, const std::filesystem::path& dir) {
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
  const std::string xp = m["x"]["path"], yp = m["y"]["path"];
  std::vector<fs::path> made;
  for (const auto& label : m["stabilizers"]) {
    const std::string stab = label.get<std::string>();
    std::string stem = "map_" + stab;
    const fs::path data = dir / "data" / (stem + ".dat");
    {
      std::ofstream d(data);
      // Grid indices, not values: the image needs a regular grid and an axis may be log-spaced.
      d << "# i j code (0 stable, 1 bouncing, 2 growing, 3 limit cycle, 4 force chatter, 5 fault, 6 error) x y\n";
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
    for (const char* kind : {"png", "svg"}) {
      const fs::path script = dir / "data" / (stem + "_" + kind + ".gp");
      const fs::path out = dir / (stem + "." + kind);
      std::ofstream s(script);
      const auto tics = [&](const char* axis, const nlohmann::json& values) {
        std::string t = std::string("set ") + axis + "tics (";
        for (std::size_t i = 0; i < values.size(); ++i) {
          char b[48];
          std::snprintf(b, sizeof b, "%s'%.3g' %zu", i ? ", " : "", values[i].get<double>(), i);
          t += b;
        }
        return t + ")\n";
      };
      s << "set terminal " << (std::string(kind) == "png" ? "pngcairo" : "svg") << " size 1000,700 font 'Sans,11'\n"
        << "set output '" << out.string() << "'\nset termoption noenhanced\n"
        << "set title 'Stability map: " << stab << " on " << m["scene"].get<std::string>() << "'\n"
        << "set xlabel '" << xp << " [SI]'\nset ylabel '" << yp << " [SI]'\n"
        << tics("x", m["x"]["values"]) << tics("y", m["y"]["values"])
        << "set xrange [-0.5:" << m["x"]["values"].size() - 0.5 << "]\nset yrange [-0.5:" << m["y"]["values"].size() - 0.5
        << "]\nset rmargin 18\n"
        << "set cbrange [-0.5:6.5]\nset palette maxcolors 7 defined (0 '#2e7d32', 1 '#f9a825', 2 '#c62828', "
           "3 '#6a1b9a', 4 '#1565c0', 5 '#424242', 6 '#9e9e9e')\n"
        << "set cbtics ('stable' 0, 'bouncing' 1, 'growing' 2, 'limit cycle' 3, 'force chatter' 4, 'fault' 5, "
           "'error' 6)\nset view map\nunset key\n"
        << "plot '" << data.string() << "' using 1:2:3 with image\n";
      s.close();
      run_gnuplot(script);
      made.push_back(out);
    }
  }
  return made;
}

}  // namespace haptic::bench
