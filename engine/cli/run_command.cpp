// haptic run SCENE: run a scene on its device, in real time or --fast, and
// print (and optionally write) what happened.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "haptic/errors.hpp"
#include "haptic/plausibility.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/simulation.hpp"
#include "haptic/simulator.hpp"
#include "haptic/view/live_source.hpp"
#include "haptic/view/view_server.hpp"

namespace haptic::cli::run_command {
namespace {

std::atomic<bool> g_stop{false};

// A viewed run without --duration lasts until it is stopped (115 days).
constexpr double kUntilStopped_s = 1e7;

extern "C" void on_signal(int) { g_stop.store(true); }

// --stabilizer NAME replaces every device's stabilizer; keys the new
// plugin does not know are dropped (and named), the rest are kept.
void use_stabilizer(Scene& scene, const std::string& name, PluginRegistry& registry) {
  std::string keys;
  for (const auto& k : replace_stabilizer(scene, name, registry)) keys += (keys.empty() ? "" : ", ") + k;
  if (!keys.empty())
    std::fprintf(stderr, "haptic: note: stabilizer \"%s\" has no key(s) %s; dropped\n", name.c_str(), keys.c_str());
}

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a scene (real time by default, --fast to simulate)");
  struct Options {
    SceneOptions scene;
    std::string stabilizer;
    std::string duration;
    bool fast = false;
    std::string record;
    std::string json;
    std::string view;
  };
  auto o = std::make_shared<Options>();
  add_scene_options(*cmd, o->scene);
  cmd->add_option("--stabilizer", o->stabilizer, "Use this stabilizer plugin instead of the scene's");
  cmd->add_option("--duration", o->duration, "How long to run, with its unit: \"2 s\" (default: the scene's duration)")
      ->type_name("TIME");
  cmd->add_flag("--fast", o->fast, "Simulate as fast as possible (simulated devices only)");
  cmd->add_option("--record", o->record, "Write the per-tick log to this CSV file")->type_name("FILE.csv");
  cmd->add_option("--json", o->json, "Write the run's figures to this JSON file")->type_name("FILE");
  cmd->add_option("--view", o->view,
                  "Serve the live 3-D view at [HOST:]PORT (host 127.0.0.1 unless given); a simulated "
                  "scene repeats until Stop, Ctrl-C or --duration (docs/view.md)")
      ->type_name("[HOST:]PORT");
  cmd->callback([o] {
    const double duration_s = o->duration.empty() ? std::nan("") : quantity_option(o->duration, "s", "--duration");
    prepare_output_file(o->record, "--record");
    prepare_output_file(o->json, "--json");
    Scene scene = load(o->scene);
    PluginRegistry& reg = registry(o->scene);
    use_stabilizer(scene, o->stabilizer, reg);
    Simulator sim(build_rig(scene, reg));
    Rig& rig = sim.rig();
    for (const auto& w : plausibility_warnings(scene, rig, reg)) std::fprintf(stderr, "haptic: warning: %s\n", w.c_str());
    for (std::size_t i = 0; i < rig.size(); ++i)
      if (o->fast && !rig.engine(i).device().simulation())
        throw Error("--fast needs simulated devices; \"" + scene.devices[i].device.plugin +
                    "\" is real hardware and runs in real time");

    RunOptions run_options;
    run_options.duration_s = std::isnan(duration_s) ? scene.duration_s : duration_s;
    if (!(run_options.duration_s > 0)) throw Error("--duration must be positive");
    run_options.realtime = !o->fast;
    const bool view = !o->view.empty();
    if (view) {
      if (o->fast) throw Error("--view runs in real time (a --fast run is over before a page loads); leave out --fast");
      if (rig.size() > 1)
        throw Error("--view shows one device; \"" + scene.file.string() + "\" has " + std::to_string(rig.size()));
      // A simulated hand's script plays again and again until the page's Stop.
      if (rig.engine(0).device().simulation()) {
        if (!o->record.empty())
          throw Error("--record with --view: a viewed simulated scene repeats, and its log's time would start "
                      "over at each repetition; record without --view, then play the log with haptic view");
        run_options.repeat_every_s = scene.duration_s;
        run_options.repeat_seed = scene.seed;
      }
      if (std::isnan(duration_s)) {
        if (!o->record.empty()) throw Error("--record with --view needs --duration (the run has no end of its own)");
        run_options.duration_s = kUntilStopped_s;
      }
    }
    run_options.stop_requested = &g_stop;
    const double rate = rig.engine(0).device().info().rate_hz;
    if (!o->record.empty()) sim.record(static_cast<std::size_t>(std::ceil(run_options.duration_s * rate)) + 1);
    std::unique_ptr<view::LiveSource> source;
    std::unique_ptr<view::ViewServer> server;
    if (view) {
      ServoChannel& channel = sim.channel();
      sim.start();  // first: an opened device may report another rate, force limit or workspace
      source = std::make_unique<view::LiveSource>(scene, reg, channel, rig.engine(0));
      server = std::make_unique<view::ViewServer>(*source, view::parse_view_address(o->view, "--view"));
      server->start();
      std::printf("haptic: view at %s (Ctrl-C or the page's Stop ends the run)\n", server->url().c_str());
      std::fflush(stdout);
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const RunReport report = sim.run(run_options);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (server) {
      source->finish(report.stop_reason);
      std::this_thread::sleep_for(std::chrono::milliseconds(300));  // pages see the run end
      server->stop();
    }

    std::printf("%s: %zu ticks, %.3f s simulated in %.3f s (%.0fx real time)\n", scene.name.c_str(),
                report.ticks, report.simulated_s, report.wall_s,
                report.wall_s > 0 ? report.simulated_s / report.wall_s : 0.0);
    for (std::size_t i = 0; i < rig.size(); ++i) {
      const TickRecord& last = rig.engine(i).last();
      const std::string who = rig.size() == 1 ? "" : " of " + rig.name(i);
      std::printf("  last tick%s: position (%.3f, %.3f, %.3f) mm, force (%.3f, %.3f, %.3f) N, %zu contact(s)\n",
                  who.c_str(), last.device.position_m.x() * 1e3, last.device.position_m.y() * 1e3,
                  last.device.position_m.z() * 1e3, last.applied_force_N.x(), last.applied_force_N.y(),
                  last.applied_force_N.z(), last.contact_count);
    }
    if (run_options.realtime)
      std::printf("  period error: p50 %.1f us, p99 %.1f us, p99.9 %.1f us, max %.1f us; %zu overrun(s)\n",
                  report.period.p50_us, report.period.p99_us, report.period.p99_9_us,
                  report.period.max_us, report.period.overruns);
    if (const Recorder* recorder = sim.recorder()) {
      recorder->write_csv(o->record);
      std::printf("  log: %s (%zu rows, %zu columns)\n", o->record.c_str(), recorder->rows(),
                  recorder->columns().size());
    }
    if (!o->json.empty()) {
      nlohmann::json out = {
          {"scene", scene.name},
          {"ticks", report.ticks},
          {"simulated_s", report.simulated_s},
          {"wall_s", report.wall_s},
          {"realtime", run_options.realtime},
          {"period_error_us",
           {{"p50", report.period.p50_us}, {"p99", report.period.p99_us},
            {"p99_9", report.period.p99_9_us}, {"max", report.period.max_us}}},
          {"overruns", report.period.overruns},
          {"skipped_periods", report.period.skipped_periods},
          {"stop_reason", report.stop_reason},
      };
      if (rig.size() > 1) {
        out["devices"] = nlohmann::json::array();
        for (std::size_t i = 0; i < rig.size(); ++i) out["devices"].push_back(rig.name(i));
      }
      std::ofstream(o->json) << out.dump(2) << "\n";
    }
    // The page's Stop is how a viewed run ends: not a fault (unless a fault came first).
    if (view && report.stopped_on_request && sim.channel().stop_requested() && !g_stop.load()) {
      std::printf("  stopped from the page, with zero force\n");
      return;
    }
    if (!report.stop_reason.empty()) {
      std::fprintf(stderr, "haptic: stopped with zero force: %s\n", report.stop_reason.c_str());
      exit_with(2);
    }
  });
}

const CommandRegistration registration{"run", &setup};

}  // namespace
}  // namespace haptic::cli::run_command
