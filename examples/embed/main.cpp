// Embedding the engine: load a scene, step it N ticks from the application's
// own loop, swap the stabilizer halfway through the servo channel, and
// report what was measured. Plugins are found beside the installed core
// library, with no environment variable.
//   embed SCENE [TICKS] [STABILIZER]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <haptic/errors.hpp>
#include <haptic/scene_builder.hpp>
#include <haptic/simulator.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENE [TICKS] [STABILIZER]\n", argv[0]);
    return 2;
  }
  try {
    const haptic::Scene scene = haptic::load_scene(argv[1]);
    const long ticks = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 2000;
    haptic::PluginRegistry registry;
    haptic::Simulator sim(haptic::build_rig(scene, registry));
    haptic::Engine& engine = sim.rig().engine(0);
    haptic::ServoChannel& channel = sim.channel();

    double max_depth = 0.0, max_force = 0.0, last_depth = 0.0, last_force = 0.0;
    for (long i = 0; i < ticks; ++i) {
      if (argc > 3 && i == ticks / 2) {
        // Built here, off the servo tick; applied (cross-faded) at the next tick boundary.
        haptic::PluginSection section{argv[3], nlohmann::json::object(), "embed: stabilizer"};
        channel.request_swap(haptic::build_stabilizer(scene, section, registry, engine.device().info()), argv[3]);
      }
      if (!sim.step()) break;  // commands, tick, publish; a simulated device advances
      channel.collect();       // the replaced stabilizer is deleted here, not on the servo path
      last_depth = engine.last().penetration_m;
      last_force = engine.last().applied_force_N.norm();
      max_depth = std::max(max_depth, last_depth);
      max_force = std::max(max_force, last_force);
    }
    sim.finish();  // zero force, forces off, device closed
    std::printf("scene %s: %ld ticks on %s with %s\n", scene.name.c_str(), ticks, engine.device().info().model.c_str(),
                channel.snapshot().stabilizer.empty() ? scene.devices[0].stabilizer.plugin.c_str()
                                                      : channel.snapshot().stabilizer.c_str());
    std::printf("penetration: last %.4f mm, max %.4f mm\n", last_depth * 1e3, max_depth * 1e3);
    std::printf("force: last %.4f N, max %.4f N\n", last_force, max_force);
    if (!engine.fault().empty()) {
      std::fprintf(stderr, "stopped: %s\n", engine.fault().c_str());
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embed: %s\n", e.what());
    return 1;
  }
}
