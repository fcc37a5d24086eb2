// Embedding the engine: load a scene, run N ticks in the application's own
// loop, and report what was measured. Plugins are found beside the installed
// core library, with no environment variable.
//   embed SCENE [TICKS] [STABILIZER]
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <haptic/engine.hpp>
#include <haptic/errors.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENE [TICKS] [STABILIZER]\n", argv[0]);
    return 2;
  }
  try {
    const haptic::Scene scene = haptic::load_scene(argv[1]);
    const long ticks = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 2000;
    haptic::PluginRegistry registry;
    auto engine = haptic::Engine::from_scene(scene, registry);
    const double period = 1.0 / engine->device().info().rate_hz;

    engine->start();
    double max_depth = 0.0, max_force = 0.0, last_depth = 0.0, last_force = 0.0;
    for (long i = 0; i < ticks; ++i) {
      if (argc > 3 && i == ticks / 2) {
        // Swap the stabilizer halfway: built here, applied at a tick boundary.
        haptic::PluginSection section{argv[3], nlohmann::json::object(), "embed: stabilizer"};
        auto retired = engine->swap_stabilizer(
            haptic::Engine::make_stabilizer(scene, section, registry, engine->device().info()));
      }
      if (!engine->tick(period)) break;
      engine->device().advance(period);  // simulated devices only; hardware ignores it
      last_depth = engine->last().penetration_m;
      last_force = engine->last().applied_force_N.norm();
      max_depth = std::max(max_depth, last_depth);
      max_force = std::max(max_force, last_force);
    }
    engine->stop();  // zero force, forces off, device closed
    std::printf("scene %s: %ld ticks on %s with %s\n", scene.name.c_str(), ticks,
                engine->device().info().model.c_str(), scene.stabilizer.plugin.c_str());
    std::printf("penetration: last %.4f mm, max %.4f mm\n", last_depth * 1e3, max_depth * 1e3);
    std::printf("force: last %.4f N, max %.4f N\n", last_force, max_force);
    if (!engine->fault().empty()) {
      std::fprintf(stderr, "stopped: %s\n", engine->fault().c_str());
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embed: %s\n", e.what());
    return 1;
  }
}
