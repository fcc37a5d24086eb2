// haptic map SCENE --x PATH=LO:HI[:N] --y PATH=LO:HI[:N]: where each
// stabilizer is stable over a grid of two scene values, as a JSON grid and a
// heat map per stabilizer.
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "command.hpp"
#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/runner/stabilizer_labels.hpp"
#include "haptic/bench/runner/stability_map.hpp"
#include "haptic/errors.hpp"
#include "haptic/bench/report/plots.hpp"
#include "haptic/override_keys.hpp"
#include "haptic/units.hpp"

namespace haptic::cli::map_command {
namespace {

// An axis of a dimensional key is written with its unit, which then labels the figure's axis; a bare
// axis of a dimensionless key stays bare.
void check_axis_units(bench::MapAxis& axis, const std::string& text, const char* option, const Scene& scene,
                      PluginRegistry& registry) {
  const auto key = override_key(scene, axis.path, registry);
  if (!key || (key->type != ConfigType::quantity && key->type != ConfigType::vector3)) return;
  if (!axis.unit.empty()) {
    const Dimension given = parse_dimension(axis.unit), expected = parse_dimension(key->unit);
    if (given != expected)
      throw Error(std::string(option) + " " + text + ": " + axis.path + " is a " + describe_dimension(expected) +
                  ", the range is in " + axis.unit + " (a " + describe_dimension(given) + ")");
    return;
  }
  for (const double v : axis.values)
    if (needs_unit(nlohmann::json(v), key->unit)) {
      const std::string range = text.substr(text.find('=') + 1);
      throw Error(needs_unit_message(std::string(option) + " " + text, range, key->unit,
                                     std::string(option) + " " + axis.path + "="));
    }
}

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("map", "Stability map: a grid of two scene values, per stabilizer (heat map)");
  struct Options {
    SceneOptions scene;
    std::string x, y, stabilizers, json, plots, duration, plot_format = "png";
    int jobs = 0;
    bool no_progress = false;
    std::string shard;
  };
  auto o = std::make_shared<Options>();
  add_scene_options(*cmd, o->scene);
  // `map merge` takes no scene and no axes; the map checks that it has them.
  cmd->get_option("scene")->required(false);
  cmd->add_option("--x", o->x,
                  "Horizontal axis: PATH=LO:HI[:N] with the unit, e.g. \"operator.grip_damping=0.1:5:8 N*s/m\" "
                  "(required)");
  cmd->add_option("--y", o->y,
                  "Vertical axis: PATH=LO:HI[:N] with the unit, e.g. \"objects.0.material.stiffness=0.5:20 N/mm\" "
                  "(required)");
  cmd->add_option("--stabilizers", o->stabilizers, "Comma-separated stabilizers (default: the scene's _bench list)");
  cmd->add_option("--duration", o->duration, "Time simulated per point, with its unit: \"4 s\" (default: the scene's)")
      ->type_name("TIME");
  cmd->add_option("--json", o->json, "Write the grid (SI units) to this file")->type_name("FILE");
  cmd->add_option("--plots", o->plots, "Draw a heat map per stabilizer into this directory")->type_name("DIR");
  cmd->add_option("--plot-format", o->plot_format, "png (default), svg, or png,svg")->type_name("FORMAT");
  cmd->add_option("--jobs,-j", o->jobs, "Parallel points (default: the number of cores)");
  cmd->add_option("--shard", o->shard,
                  "Run only slice I of N of the grid rows (a row: one stabilizer at one y; 1 <= I <= N); join "
                  "slices with `map merge`")
      ->type_name("I/N");
  cmd->add_flag("--no-progress", o->no_progress, "No progress bar");

  auto* merge = add_merge_subcommand(*cmd, &bench::merge_maps, "points", "map");

  cmd->callback([o, merge] {
    if (merge->parsed()) return;
    if (o->scene.scene.empty()) throw Error("map: give a scene file (or `map merge OUT IN...`)");
    if (o->x.empty() || o->y.empty()) throw Error(std::string("map: ") + (o->x.empty() ? "--x" : "--y") +
                                                  " is required: PATH=LO:HI[:N] with the unit");
    if (o->scene.operator_sample != 0) throw Error("map: --operator-sample is not used here; map over operator.* paths");
    prepare_output_file(o->json, "--json");
    const auto formats = bench::plot_formats(o->plot_format, "--plot-format");
    prepare_output_dir(o->plots, "--plots");
    if (!o->plots.empty()) bench::check_gnuplot("--plots");
    PluginRegistry& reg = registry(o->scene);
    const bench::BenchScene b = load_bench(o->scene, reg);
    auto x = bench::parse_map_axis(o->x, "--x"), y = bench::parse_map_axis(o->y, "--y");
    check_axis_units(x, o->x, "--x", b.scene, reg);
    check_axis_units(y, o->y, "--y", b.scene, reg);
    bench::MapOptions m;
    m.settings = b.bench.value("settings", nlohmann::json::object());
    if (!o->stabilizers.empty()) {
      m.stabilizers = split_list(o->stabilizers);
    } else if (b.bench.contains("stabilizers")) {
      m.stabilizers = b.bench["stabilizers"].get<std::vector<std::string>>();
    } else {
      m.stabilizers = {b.scene.devices[0].stabilizer.plugin};
    }
    for (const auto& s : m.stabilizers) bench::check_label(s, m.settings, reg, o->scene.scene);
    m.overrides = o->scene.overrides;
    m.duration_s = o->duration.empty() ? 0.0 : quantity_option(o->duration, "s", "--duration");
    m.jobs = o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    m.progress = !o->no_progress;
    if (!o->shard.empty()) m.shard = bench::parse_shard(o->shard);
    const nlohmann::json grid = bench::stability_map(o->scene.scene, x, y, reg, m);
    // A text map per stabilizer: rows from the largest y down, one letter per point.
    // Values in the units the axes were written in.
    const double xs = bench::axis_scale(x), ys = bench::axis_scale(y);
    const auto label = [](const bench::MapAxis& a) { return a.path + (a.unit.empty() ? "" : " [" + a.unit + "]"); };
    for (const auto& stab : m.stabilizers) {
      std::printf("%s (x: %s, y: %s; . stable, b bouncing, g growing, l limit cycle, c force chatter, f fault, "
                  "e error)\n", stab.c_str(), label(x).c_str(), label(y).c_str());
      for (std::size_t j = y.values.size(); j-- > 0;) {
        std::string row;  // empty for a row of another slice
        for (const auto& p : grid["points"])
          if (p["stabilizer"] == stab && p["y"].get<double>() == y.values[j]) {
            const std::string k = p.contains("error") ? "e" : p.value("instability", std::string("?"));
            row += k == "none" ? '.' : k == "limit_cycle" ? 'l' : k == "force_chatter" ? 'c' : k[0];
          }
        if (!row.empty()) std::printf("  %10.4g  %s\n", y.values[j] / ys, row.c_str());
      }
      std::printf("  %10s  x from %.4g to %.4g\n", "", x.values.front() / xs, x.values.back() / xs);
    }
    if (!o->json.empty()) {
      std::ofstream out(o->json);
      if (!out) throw Error("cannot write " + o->json);
      out << grid.dump(2) << "\n";
    }
    if (!o->plots.empty()) {
      const auto files = bench::map_plots(grid, o->plots, formats);
      std::printf("plots: %zu figure(s) in %s\n", files.size(), o->plots.c_str());
    }
  });
}

const CommandRegistration registration{"map", &setup};

}  // namespace
}  // namespace haptic::cli::map_command
