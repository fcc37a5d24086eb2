// haptic soak SCENE: the scene for hours of servo ticks in fast mode, a
// randomized hand per segment and stabilizer swaps every few seconds,
// checking memory, the energy balance, allocations and swap steps
// (bench/soak.hpp). Exits 1 when a check fails.
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "haptic/bench/report/progress_bar.hpp"
#include "haptic/bench/perf/soak.hpp"
#include "haptic/bench/report/table.hpp"
#include "haptic/errors.hpp"
#include "haptic/support/allocation_counter.hpp"

namespace haptic::cli::soak_command {
namespace {

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("soak", "Run a scene for hours of servo ticks (randomized hands, stabilizer swaps) "
                                         "and check memory, energy balance, allocations and swap steps");
  struct Options {
    SceneOptions scene;
    double hours = 24.0;
    std::string swap_every = "5 s";
    int operators = 20;
    std::string stabilizers, json;
    bool no_progress = false;
  };
  auto o = std::make_shared<Options>();
  add_scene_options(*cmd, o->scene);
  cmd->add_option("--hours", o->hours, "Simulated hours of servo ticks (default 24: 86.4 M ticks at 1 kHz)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--swap-every", o->swap_every, "Time between stabilizer swaps, with its unit (default \"5 s\"; 0 = none)")
      ->type_name("TIME");
  cmd->add_option("--stabilizers", o->stabilizers, "Labels the swaps cycle through (default: the scene's _bench list)");
  cmd->add_option("--operators", o->operators, "Population samples, one per scene-long segment (default 20)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--json", o->json, "Write the figures (SI units) to this file")->type_name("FILE");
  cmd->add_flag("--no-progress", o->no_progress, "No progress bar");
  cmd->callback([o] {
    const double swap_every_s = quantity_option(o->swap_every, "s", "--swap-every");
    if (swap_every_s < 0) throw Error("--swap-every \"" + o->swap_every + "\": expected a time >= 0");
    prepare_output_file(o->json, "--json");
    PluginRegistry& reg = registry(o->scene);
    const bench::BenchScene b = load_bench(o->scene, reg);
    bench::SoakOptions s;
    s.simulated_s = o->hours * 3600.0;
    s.swap_every_s = swap_every_s;
    s.operators = o->operators;
    s.stabilizers = split_list(o->stabilizers);
    bench::ProgressBar bar(1000, "soak", !o->no_progress);
    std::size_t shown = 0;
    const auto r = bench::run_soak(b, reg, s, [] { return support::allocation_count(); },
                                   [&](double done) {
                                     for (; shown < static_cast<std::size_t>(done * 1000); ++shown) bar.advance();
                                   });
    bar.finish();
    bench::Table t({"figure", "value"});
    t.add_row({"servo ticks", std::to_string(r.ticks)});
    t.add_row({"simulated", bench::fixed(r.simulated_s / 3600.0, 3) + " h in " + bench::fixed(r.wall_s, 1) +
                                " s wall (" + bench::fixed(r.ticks / std::max(r.wall_s, 1e-9) / 1e6, 2) + " M ticks/s)"});
    t.add_row({"segments (hands), swaps", std::to_string(r.segments) + ", " + std::to_string(r.swaps)});
    t.add_row({"resident memory warm / max / end", bench::fixed(r.rss_warm_MiB, 1) + " / " +
                                                       bench::fixed(r.rss_max_MiB, 1) + " / " +
                                                       bench::fixed(r.rss_end_MiB, 1) + " MiB"});
    char energy[96];
    std::snprintf(energy, sizeof energy, "%.3g J of terms up to %.3g J", r.energy_residual_J, r.energy_scale_J);
    t.add_row({"energy balance residual", energy});
    t.add_row({"allocations inside ticks", std::to_string(r.tick_allocations)});
    t.add_row({"largest force step in a swap blend", bench::fixed(r.swap_step_N, 3) + " N (bound " +
                                                         bench::fixed(r.swap_step_bound_N, 3) + " N)"});
    std::printf("%s\n%s\n", b.scene.name.c_str(), t.render().c_str());
    const std::string failures = r.failures();
    std::printf("%s", failures.empty() ? "every check held\n" : failures.c_str());
    if (!o->json.empty()) {
      std::ofstream(o->json) << nlohmann::json{{"scene", b.scene.name},
                                               {"ticks", r.ticks},
                                               {"simulated_s", r.simulated_s},
                                               {"wall_s", r.wall_s},
                                               {"segments", r.segments},
                                               {"swaps", r.swaps},
                                               {"rss_MiB", {{"warm", r.rss_warm_MiB}, {"max", r.rss_max_MiB},
                                                            {"end", r.rss_end_MiB}}},
                                               {"energy_residual_J", r.energy_residual_J},
                                               {"energy_scale_J", r.energy_scale_J},
                                               {"tick_allocations", r.tick_allocations},
                                               {"swap_step_N", r.swap_step_N},
                                               {"swap_step_bound_N", r.swap_step_bound_N},
                                               {"stop_reason", r.stop_reason},
                                               {"failures", failures}}
                                                .dump(2)
                                         << "\n";
    }
    if (!failures.empty()) exit_with(1);
  });
}

const CommandRegistration registration{"soak", &setup};

}  // namespace
}  // namespace haptic::cli::soak_command
