// haptic perf: the engine's speed figures, printed and (--json) written.
//   default     simulation speed (simulated s per wall s), tick compute
//               time and the recorder's cost per column of each scene
//   --servo     real-time period statistics at 1 kHz and 10 kHz
//   --collision per-tick collision + proxy cost (see docs/collision.md)
//   --workloads the jobs researchers wait on (scenes/perf/workloads.json), timed
//               as child processes: wall, CPU, peak memory
//   --compare   each figure against a saved --json run, as a ratio
//   --against   the same, against another binary measured in this run (before
//               and after a change, side by side), with --workloads whether the
//               two printed the same results
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "haptic/bench/perf/collision_cost.hpp"
#include "haptic/bench/perf/perf_compare.hpp"
#include "haptic/bench/perf/simulation_speed.hpp"
#include "haptic/bench/report/table.hpp"
#include "haptic/bench/perf/tick_cost.hpp"
#include "haptic/bench/perf/workloads.hpp"
#include "haptic/errors.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/simulator.hpp"

namespace haptic::cli::perf_command {
namespace {

struct Options {
  std::vector<std::string> scenes{"scenes/flat_wall.json", "scenes/perf/flat_wall_hand.json"};
  std::vector<std::string> plugin_paths;
  bool servo = false;
  bool collision = false;
  std::size_t collision_ticks = 50000;
  std::string work_dir = "build/perf";
  std::string collision_cases = "scenes/perf/collision_cost.json";
  std::string servo_duration = "10 s";
  double servo_duration_s = 10.0;
  bool workloads = false;
  std::string workloads_file = "scenes/perf/workloads.json";
  std::string json;
  std::string compare;  // a saved --json run to print each figure against
  std::string against;  // another haptic binary, measured in this run
  std::vector<std::string> arguments;  // this command's own, for --against to run again
};

std::string this_binary() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

// The other binary's figures for the same options: `OTHER perf ... --json`, in this run.
nlohmann::json measure_other(const Options& o) {
  std::filesystem::path file = std::filesystem::temp_directory_path() / ("haptic-against-" + std::to_string(getpid()) + ".json");
  bench::Workload w{"perf", "", o.arguments};
  w.args.insert(w.args.end(), {"--json", file.string()});
  bench::run_workload(o.against, w);
  nlohmann::json figures = read_json_document(file.string(), "the other binary's `haptic perf --json`");
  std::filesystem::remove(file);
  return figures;
}

nlohmann::json workload_figures(const Options& o) {
  const auto workloads =
      bench::read_workloads(read_json_document(o.workloads_file, "workloads"), o.workloads_file);
  const std::string self = this_binary();
  const bool against = !o.against.empty();
  std::vector<std::string> header{"workload"};
  if (against)
    header.insert(header.end(), {"before s", "after s", "speed-up", "before cpu s", "after cpu s", "before MiB",
                                 "after MiB", "same results"});
  else
    header.insert(header.end(), {"wall s", "cpu s", "MiB"});
  bench::Table table(header);
  table.left_align(0);
  nlohmann::json out = nlohmann::json::array();
  const auto figures = [](const bench::WorkloadRun& r) {
    return nlohmann::json{{"wall_s", r.wall_s}, {"cpu_s", r.cpu_s}, {"max_rss_MiB", r.max_rss_MiB}};
  };
  for (const auto& w : workloads) {
    // The other binary first, then this one: each starts with the same files cached.
    const bench::WorkloadRun before = against ? bench::run_workload(o.against, w) : bench::WorkloadRun{};
    const bench::WorkloadRun now = bench::run_workload(self, w);
    nlohmann::json entry = figures(now);
    entry["name"] = w.name;
    entry["description"] = w.description;
    if (against) {
      const bool same = bench::results_of(before.output) == bench::results_of(now.output);
      entry["before"] = figures(before);
      entry["same_results"] = same;
      table.add_row({w.name, bench::fixed(before.wall_s, 2), bench::fixed(now.wall_s, 2),
                     bench::fixed(before.wall_s / now.wall_s, 2), bench::fixed(before.cpu_s, 2),
                     bench::fixed(now.cpu_s, 2), bench::fixed(before.max_rss_MiB, 1),
                     bench::fixed(now.max_rss_MiB, 1), same ? "yes" : "NO"});
    } else {
      table.add_row({w.name, bench::fixed(now.wall_s, 2), bench::fixed(now.cpu_s, 2),
                     bench::fixed(now.max_rss_MiB, 1)});
    }
    out.push_back(entry);
  }
  std::printf("Workloads (%s), each a child process: wall and CPU time (all its threads), peak resident memory%s\n%s\n",
              o.workloads_file.c_str(), against ? ("; before: " + o.against + ", after: this binary").c_str() : "",
              table.render().c_str());
  if (against)
    std::printf("same results: the two printed the same output, the lines with wall times left out\n\n");
  return out;
}

// The saved run --compare names, checked before anything is measured.
nlohmann::json load_base(const Options& o) {
  if (!std::filesystem::is_regular_file(o.compare))
    throw Error("--compare " + o.compare + ": no such file (save one with `haptic perf --json " + o.compare +
                "`); nothing was run");
  const nlohmann::json base = read_json_document(o.compare, "a saved `haptic perf --json` run");
  std::vector<std::string> scenes;
  if (!o.collision)
    for (const auto& path : o.scenes) scenes.push_back(load_scene(path).name);
  bench::check_perf_base(base, o.collision ? bench::kPerfCollisionKind : bench::kPerfSimulationKind, scenes,
                         o.servo, o.compare);
  return base;
}

nlohmann::json simulation_figures(const Options& o, PluginRegistry& registry) {
  nlohmann::json out = nlohmann::json::array();
  bench::Table table({"scene", "simulated s", "x real time", "ns/tick", "cpu ns/tick", "tick p50 us",
                      "tick p99 us", "tick max us"});
  for (const auto& path : o.scenes) {
    const Scene scene = load_scene(path);
    const auto speed = bench::measure_simulation_speed(scene, registry);
    const auto cost = bench::measure_tick_cost(scene, registry);
    table.add_row({scene.name, bench::fixed(speed.simulated_s, 1), bench::fixed(speed.x_realtime, 0),
                   bench::fixed(speed.ns_per_tick, 0), bench::fixed(speed.cpu_ns_per_tick, 0),
                   bench::fixed(cost.p50_us, 2),
                   bench::fixed(cost.p99_us, 2), bench::fixed(cost.max_us, 1)});
    out.push_back({{"scene", scene.name},
                   {"sim_speed_x_realtime", speed.x_realtime},
                   {"median_sim_speed_x_realtime", speed.median_x_realtime},
                   {"ns_per_tick", speed.ns_per_tick},
                   // From the thread's CPU time: what a loaded machine moves least.
                   {"cpu_x_realtime", speed.cpu_x_realtime},
                   {"cpu_ns_per_tick", speed.cpu_ns_per_tick},
                   {"tick_compute_us", {{"p50", cost.p50_us}, {"p99", cost.p99_us},
                                        {"p99_9", cost.p99_9_us}, {"max", cost.max_us}}}});
  }
  std::printf("Simulation speed and tick compute time (one core, fast mode)\n%s\n", table.render().c_str());
  return out;
}

// The same runs with the per-tick recorder on (room for every tick, reserved
// before the run): what a recorded column costs a tick, from CPU times.
void recorder_figures(const Options& o, PluginRegistry& registry, nlohmann::json& simulation) {
  bench::Table table({"scene", "columns", "cpu ns/tick off", "cpu ns/tick on", "added ns/tick", "ns/column"});
  bench::SimulationSpeedOptions recorded;
  recorded.record = true;
  for (std::size_t i = 0; i < o.scenes.size(); ++i) {
    const Scene scene = load_scene(o.scenes[i]);
    const auto speed = bench::measure_simulation_speed(scene, registry, recorded);
    nlohmann::json& figures = simulation[i];
    const double off = figures["cpu_ns_per_tick"].get<double>();
    const double added = speed.cpu_ns_per_tick - off;
    const double per_column = speed.recorded_columns ? added / static_cast<double>(speed.recorded_columns) : 0.0;
    table.add_row({scene.name, std::to_string(speed.recorded_columns), bench::fixed(off, 0),
                   bench::fixed(speed.cpu_ns_per_tick, 0), bench::fixed(added, 0), bench::fixed(per_column, 2)});
    figures["recorder"] = {{"columns", speed.recorded_columns},
                           {"cpu_ns_per_tick", speed.cpu_ns_per_tick},
                           {"cpu_ns_per_column", per_column}};
  }
  std::printf("The per-tick recorder's cost (the same scenes, recorder on; CPU time, best of 3)\n%s\n",
              table.render().c_str());
}

nlohmann::json servo_figures(const Options& o, PluginRegistry& registry) {
  nlohmann::json out = nlohmann::json::array();
  bench::Table table({"rate Hz", "ticks", "period err p50 us", "p99 us", "p99.9 us", "max us", "overruns"});
  for (const double rate : {1000.0, 10000.0}) {
    const std::string override_rate = "device.rate=" + std::to_string(rate);
    const std::vector<std::string> overrides{override_rate};
    const Scene scene = load_scene(o.scenes.front(), overrides);
    Simulator sim(build_rig(scene, registry));
    RunOptions run_options;
    run_options.duration_s = o.servo_duration_s;
    run_options.realtime = true;
    run_options.max_consecutive_overruns = 1u << 30;  // measure, do not stop
    const RunReport r = sim.run(run_options);
    table.add_row({bench::fixed(rate, 0), std::to_string(r.ticks), bench::fixed(r.period.p50_us, 1),
                   bench::fixed(r.period.p99_us, 1), bench::fixed(r.period.p99_9_us, 1),
                   bench::fixed(r.period.max_us, 1), std::to_string(r.period.overruns)});
    out.push_back({{"rate_hz", rate},
                   {"ticks", r.ticks},
                   {"period_error_us", {{"p50", r.period.p50_us}, {"p99", r.period.p99_us},
                                        {"p99_9", r.period.p99_9_us}, {"max", r.period.max_us}}},
                   {"overruns", r.period.overruns},
                   {"skipped_periods", r.period.skipped_periods}});
  }
  std::printf("Real-time servo loop, %s, %.0f s per rate\n%s\n", o.scenes.front().c_str(),
              o.servo_duration_s, table.render().c_str());
  return out;
}

nlohmann::json collision_figures(const Options& o, PluginRegistry& registry) {
  std::filesystem::create_directories(o.work_dir);
  const auto cases = bench::standard_collision_cases(
      o.work_dir, o.collision_ticks, read_json_document(o.collision_cases, "collision cases"), o.collision_cases);
  const auto report = bench::measure_collision_cost(cases, registry);
  std::printf("Collision + proxy cost per tick (meshes written to %s)\n%s\n", o.work_dir.c_str(),
              bench::format_collision_cost(report).c_str());
  return bench::to_json(report);
}

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("perf", "Measure simulation speed, tick cost, servo timing, collision cost");
  auto o = std::make_shared<Options>();
  cmd->add_option("scenes", o->scenes, "Scenes to measure (default: the flat wall, with a push and with a hand)");
  cmd->add_flag("--servo", o->servo, "Also run the real-time loop at 1 kHz and 10 kHz");
  cmd->add_option("--servo-duration", o->servo_duration, "Time per rate for --servo, with its unit (default \"10 s\")")
      ->type_name("TIME");
  cmd->add_flag("--collision", o->collision, "Measure the collision + proxy cost per tick instead");
  cmd->add_option("--collision-ticks", o->collision_ticks, "Timed ticks per collision case (default 50000)");
  cmd->add_option("--collision-cases", o->collision_cases,
                  "The backends --collision measures (default scenes/perf/collision_cost.json)")
      ->type_name("FILE");
  cmd->add_option("--work-dir", o->work_dir, "Where --collision writes its generated meshes (default build/perf)");
  cmd->add_option("--json", o->json, "Write the figures to this JSON file")->type_name("FILE");
  cmd->add_option("--compare", o->compare,
                  "Also print each figure as a ratio against a run saved with --json (same scenes and options)")
      ->type_name("BASE.json");
  cmd->add_option("--plugin-path", o->plugin_paths, "Extra plugin directory")->type_name("DIR");
  cmd->add_flag("--workloads", o->workloads,
                "Time the jobs researchers wait on instead (population benches, Z-width), each a child process");
  cmd->add_option("--workloads-file", o->workloads_file,
                  "The workloads --workloads times (default scenes/perf/workloads.json)")
      ->type_name("FILE");
  cmd->add_option("--against", o->against,
                  "Also measure this other haptic binary in the same run and print each figure as a ratio "
                  "(before/after a change)")
      ->type_name("OTHER_HAPTIC");
  cmd->callback([o, cmd] {
    if (!o->against.empty() && !o->compare.empty())
      throw Error("--against and --compare: give one (both say what to compare with)");
    if (!o->against.empty() && !std::filesystem::is_regular_file(o->against))
      throw Error("--against " + o->against + ": no such binary; nothing was run");
    if (o->workloads && (o->collision || o->servo))
      throw Error("--workloads times whole commands; measure --collision or --servo in a run of their own");
    if (o->workloads && !o->compare.empty())
      throw Error("--workloads compares with another binary in the same run: use --against OTHER_HAPTIC");
    if (o->workloads) {
      prepare_output_file(o->json, "--json");
      nlohmann::json out{{"kind", bench::kPerfWorkloadsKind}, {"workloads", workload_figures(*o)}};
      if (!o->json.empty()) std::ofstream(o->json) << out.dump(2) << "\n";
      return;
    }
    // What --against runs again: this command's options without --against and --json.
    for (const CLI::Option* opt : cmd->get_options()) {
      const std::string name = opt->get_name();
      if (opt->count() == 0 || name == "--against" || name == "--json" || name == "--help" || name == "--compare")
        continue;
      if (opt->get_type_size() == 0) {
        o->arguments.push_back(name);
        continue;
      }
      for (const auto& value : opt->results()) {
        if (!opt->get_lnames().empty()) o->arguments.push_back(name);
        o->arguments.push_back(value);
      }
    }
    o->arguments.insert(o->arguments.begin(), "perf");
    o->servo_duration_s = quantity_option(o->servo_duration, "s", "--servo-duration");
    prepare_output_file(o->json, "--json");
    const nlohmann::json base = !o->against.empty() ? measure_other(*o)
                                : o->compare.empty()  ? nlohmann::json()
                                                      : load_base(*o);
    SceneOptions scene_options;
    scene_options.plugin_paths = o->plugin_paths;
    PluginRegistry& registry = cli::registry(scene_options);
    nlohmann::json out = nlohmann::json::object();
    if (o->collision) {
      out = collision_figures(*o, registry);
      out["kind"] = bench::kPerfCollisionKind;
    } else {
      out["kind"] = bench::kPerfSimulationKind;
      out["simulation"] = simulation_figures(*o, registry);
      recorder_figures(*o, registry, out["simulation"]);
      // The headline figure: the flat wall with a hand operator (the last default scene).
      out["sim_speed_x_realtime"] = out["simulation"].back()["sim_speed_x_realtime"];
      if (o->servo) out["servo"] = servo_figures(*o, registry);
    }
    if (!o->json.empty()) std::ofstream(o->json) << out.dump(2) << "\n";
    const std::string base_name = o->against.empty() ? o->compare : o->against;
    if (!base_name.empty())
      std::printf("Against %s (now/base; speed-up above 1 is faster)\n%s\n", base_name.c_str(),
                  bench::format_comparison(bench::compare_perf(base, out, base_name)).c_str());
  });
}

const CommandRegistration registration{"perf", &setup};

}  // namespace
}  // namespace haptic::cli::perf_command
