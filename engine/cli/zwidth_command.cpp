// haptic zwidth SCENE: each stabilizer's largest stable stiffness on each
// device profile (and over virtual damping, the stable (K, B) region), by
// bisection over randomized operators.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "command.hpp"
#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/runner/stabilizer_labels.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/bench/runner/run_matrix.hpp"
#include "haptic/bench/runner/zwidth.hpp"
#include "haptic/bench/report/plots.hpp"
#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic::cli::zwidth_command {
namespace {


void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("zwidth",
                                 "Largest stable stiffness of each stabilizer per device profile (Z-width), by "
                                 "bisection over randomized operators");
  struct Options {
    SceneOptions scene;
    std::string stabilizers, devices, damping = "0", k_min = "0.1 N/mm", k_max = "50 N/mm", json, plots, duration, plot_format = "png";
    int operators = 20, steps = 8, jobs = 0;
    double fraction = 0.95;
    bool no_progress = false;
    std::string shard;
  };
  auto o = std::make_shared<Options>();
  add_scene_options(*cmd, o->scene);
  // `zwidth merge` takes no scene; the search checks that it has one.
  cmd->get_option("scene")->required(false);
  cmd->add_option("--stabilizers", o->stabilizers, "Comma-separated stabilizers (default: the scene's _bench list)");
  cmd->add_option("--devices", o->devices,
                  "Comma-separated device profiles (default: the scene's), e.g. phantom_premium_1_5,phantom_omni");
  cmd->add_option("--damping", o->damping,
                  "Virtual damping B of the objects, a list with its unit (\"0,0.2,0.4 N*s/m\"): the (K, B) region");
  cmd->add_option("--operators", o->operators,
                  "Operator population per stiffness (docs/operators.md, \"Populations\"; default 20)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--fraction", o->fraction, "Share of the population that must be stable (default 0.95)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--k-min", o->k_min, "Lower end of the search (default 0.1 N/mm)");
  cmd->add_option("--k-max", o->k_max, "Upper end of the search (default 50 N/mm)");
  cmd->add_option("--steps", o->steps, "Bisection steps in log K (default 8)");
  cmd->add_option("--duration", o->duration, "Time simulated per run, with its unit: \"4 s\" (default: the scene's)")
      ->type_name("TIME");
  cmd->add_option("--jobs,-j", o->jobs, "Parallel searches (default: the number of cores)");
  cmd->add_option("--json", o->json, "Write the result (SI units) to this file")->type_name("FILE");
  cmd->add_option("--plots", o->plots, "Draw figures into this directory")->type_name("DIR");
  cmd->add_option("--plot-format", o->plot_format, "png (default), svg, or png,svg")->type_name("FORMAT");
  cmd->add_option("--shard", o->shard,
                  "Search only slice I of N of the (profile, stabilizer) pairs (1 <= I <= N); join slices with "
                  "`zwidth merge`")
      ->type_name("I/N");
  cmd->add_flag("--no-progress", o->no_progress, "No progress bar");

  auto* merge = add_merge_subcommand(*cmd, &bench::merge_zwidth, "cells", "Z-width run");

  cmd->callback([o, merge] {
    if (merge->parsed()) return;
    if (o->scene.scene.empty()) throw Error("zwidth: give a scene file (or `zwidth merge OUT IN...`)");
    prepare_output_file(o->json, "--json");
    const auto formats = bench::plot_formats(o->plot_format, "--plot-format");
    prepare_output_dir(o->plots, "--plots");
    if (!o->plots.empty()) bench::check_gnuplot("--plots");
    PluginRegistry& reg = registry(o->scene);
    const bench::BenchScene b = load_bench(o->scene, reg);
    bench::ZWidthOptions z;
    z.settings = b.bench.value("settings", nlohmann::json::object());
    if (!o->stabilizers.empty()) z.stabilizers = split_list(o->stabilizers);
    else if (b.bench.contains("stabilizers")) z.stabilizers = b.bench["stabilizers"].get<std::vector<std::string>>();
    else z.stabilizers = {b.scene.devices[0].stabilizer.plugin};
    for (const auto& s : z.stabilizers) bench::check_label(s, z.settings, reg, o->scene.scene);
    z.devices = split_list(o->devices);
    z.damping.clear();
    z.damping = bench::parse_quantity_list(o->damping, "N*s/m", "--damping");
    // The population needs a hand; say so before any search starts.
    try {
      build_engine(with_operator_sample(b.scene, 1), reg);
    } catch (const Error& e) {
      throw Error(o->scene.scene + ": zwidth: " + e.what());
    }
    z.operators = std::max(1, o->operators);
    z.min_stable_fraction = o->fraction;
    z.k_min_N_per_m = quantity_option(o->k_min, "N/m", "--k-min");
    z.k_max_N_per_m = quantity_option(o->k_max, "N/m", "--k-max");
    if (!(z.k_min_N_per_m > 0 && z.k_max_N_per_m > z.k_min_N_per_m)) throw Error("zwidth: need 0 < --k-min < --k-max");
    z.steps = std::max(0, o->steps);
    z.duration_s = o->duration.empty() ? 0.0 : quantity_option(o->duration, "s", "--duration");
    z.overrides = o->scene.overrides;
    z.jobs = o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    z.progress = !o->no_progress;
    if (!o->shard.empty()) z.shard = bench::parse_shard(o->shard);
    const auto cells = bench::zwidth(o->scene.scene, reg, z);
    std::fputs(bench::zwidth_table(cells).c_str(), stdout);
    if (!o->json.empty()) std::ofstream(o->json) << bench::zwidth_json(cells, z, o->scene.scene).dump(2) << "\n";
    if (!o->plots.empty()) {
      const auto files = bench::zwidth_plots(cells, o->plots, z, formats);
      std::printf("plots: %zu figure(s) in %s\n", files.size(), o->plots.c_str());
    }
  });
}

const CommandRegistration registration{"zwidth", &setup};

}  // namespace
}  // namespace haptic::cli::zwidth_command
