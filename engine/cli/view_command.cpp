// haptic view LOG.csv: serve the live view's page for a recorded log, with
// play, pause, seek and speed (docs/view.md).
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "command.hpp"
#include "haptic/errors.hpp"
#include "haptic/view/log_source.hpp"
#include "haptic/view/view_server.hpp"

namespace haptic::cli::view_command {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_view_signal(int) { g_stop.store(true); }

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("view", "Play a recorded log (haptic run --record) in the browser view");
  struct Options {
    std::string log;
    SceneOptions scene;
    std::string device;
    std::string address = "8080";
    double speed = 1.0;
    bool paused = false;
    std::string serve_for = "0 s";
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("log", o->log, "The log, a CSV of haptic run --record")->required()->type_name("LOG.csv");
  cmd->add_option("--scene", o->scene.scene, "The scene the log was recorded on (draws its objects)")
      ->type_name("SCENE.json");
  cmd->add_option("--set", o->scene.overrides, "Override a scene value: PATH=VALUE (repeatable)");
  cmd->add_option("--device", o->device, "The device to show, in a log of several (its column prefix)");
  cmd->add_option("--port", o->address, "Serve at [HOST:]PORT (host 127.0.0.1 unless given)")
      ->type_name("[HOST:]PORT");
  cmd->add_option("--speed", o->speed, "Playback speed, 0.01 to 100 (1 = real time)");
  cmd->add_flag("--paused", o->paused, "Start paused");
  cmd->add_option("--serve-for", o->serve_for, "Stop serving after this time, with its unit: \"30 s\" (0 = until Ctrl-C)")
      ->type_name("TIME");
  cmd->callback([o] {
    const double serve_s = quantity_option(o->serve_for, "s", "--serve-for");
    std::optional<Scene> scene;
    if (!o->scene.scene.empty()) scene = load(o->scene);
    view::LogSource source(o->log, scene ? &*scene : nullptr, o->device);
    std::vector<nlohmann::json> none;
    const auto answer = source.command({{"type", "speed"}, {"speed", o->speed}}, none);
    if (!answer["ok"].get<bool>()) throw Error("--speed: " + answer["message"].get<std::string>());
    if (o->paused) source.command({{"type", "pause"}}, none);
    view::ViewServer server(source, view::parse_view_address(o->address, "--port"));
    server.start();
    std::printf("haptic: view of %s (%zu rows, %.3f s) at %s (Ctrl-C ends)\n", o->log.c_str(), source.rows(),
                source.end_s() - source.start_s(), server.url().c_str());
    std::fflush(stdout);
    std::signal(SIGINT, on_view_signal);
    std::signal(SIGTERM, on_view_signal);
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(serve_s);
    while (!g_stop.load() && (serve_s <= 0 || std::chrono::steady_clock::now() < until))
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    server.stop();
  });
}

const CommandRegistration registration{"view", &setup};

}  // namespace
}  // namespace haptic::cli::view_command
