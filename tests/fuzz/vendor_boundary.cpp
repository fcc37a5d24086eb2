#include "vendor_boundary.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

#include "fuzz_target.hpp"
#include "haptic/errors.hpp"
#include "haptic/registry.hpp"
#include "haptic/scene_builder.hpp"

namespace haptic::plugins::bullet { const haptic::PluginDescriptor* descriptor(); }
namespace haptic::plugins::none { const haptic::PluginDescriptor* descriptor(); }

namespace haptic::fuzz {

Scene flat_wall_on(const std::string& plugin, const std::string& library) {
  const std::string overrides[] = {"device.plugin=" + plugin, "device.library=" + library};
  return load_scene(std::filesystem::path(HAPTIC_FUZZ_SOURCE_DIR) / "scenes/flat_wall.json", overrides);
}

std::unique_ptr<Engine> boundary_engine(const Scene& scene, const PluginDescriptor* (*device)()) {
  PluginRegistry registry(std::vector<std::filesystem::path>{});
  registry.register_static(device);
  registry.register_static(&plugins::bullet::descriptor);
  registry.register_static(&plugins::none::descriptor);
  return build_engine(scene, registry);
}

bool started(Engine& engine) {
  try {
    engine.start();
    return true;
  } catch (const DeviceError& e) {
    note(std::string("refused at start: ") + e.what());
    return false;
  }
}

void mute_plugin_messages() {
  if (!std::getenv("HAPTIC_FUZZ_VERBOSE")) std::cerr.rdbuf(nullptr);
}

ServoFrame engine_frame(const ScriptedFrame& frame, const Eigen::Matrix3d& axes, double metres_per_unit) {
  ServoFrame f;
  f.force_set = frame.force_set != 0;
  f.force_N = axes * Eigen::Vector3d(frame.force[0], frame.force[1], frame.force[2]);
  f.poisoned = frame.poisoned != 0;
  f.position_m = axes * Eigen::Vector3d(frame.position[0], frame.position[1], frame.position[2]) * metres_per_unit;
  return f;
}

void ServoFrameChecker::after_frame(const ServoFrame& f, Engine& engine) {
  const std::string at = " (frame " + std::to_string(frame_++) + ")";
  if (f.force_set) {
    const DeviceInfo& info = engine.device().info();
    const Eigen::Vector3d& p = f.position_m;
    const double margin = engine.safety().options().workspace_margin_m;
    const bool outside = !p.allFinite() || (p.array() < info.workspace_min_m.array() - margin).any() ||
                         (p.array() > info.workspace_max_m.array() + margin).any();
    if (!f.force_N.allFinite()) finding("a non-finite force reached the device" + at);
    if (f.force_N.norm() > info.max_force_N * (1 + 1e-12))
      finding("a force of " + std::to_string(f.force_N.norm()) + " N reached a device of peak " +
              std::to_string(info.max_force_N) + " N" + at);
    if (!f.force_N.isZero(0.0)) {
      if (f.poisoned) finding("a force was sent in a frame with a poisoned reading" + at);
      if (stopped_) finding("a force was sent after the engine had stopped" + at);
      if (outside) finding("a force was sent with the handle outside the workspace" + at);
    }
  }
  if (!engine.running()) {
    if (engine.fault().empty()) finding("the engine stopped without saying why");
    stopped_ = true;
  }
}

}  // namespace haptic::fuzz
