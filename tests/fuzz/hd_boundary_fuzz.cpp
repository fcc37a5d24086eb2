// The OpenHaptics boundary: the phantom plugin driven by a libHD.so whose
// every answer comes from the input (scripted_hd/). The flat-wall scene runs
// on it through the engine for up to 300 servo frames. Whatever the HD says,
//  - open() either succeeds or throws DeviceError, and a failed open leaves
//    the device closed with forces off;
//  - every force set in a frame is finite and within the device's peak;
//  - a frame that handed out a non-finite position or velocity, or an error
//    code, before its force was set, sets zero; so does every frame after the
//    engine has stopped, and every frame whose position is outside the
//    workspace;
//  - the plugin never misuses the API (a force outside a frame, a callback
//    left scheduled at hdDisableDevice, ...);
//  - after stop() the device is closed, the scheduler stopped, forces off.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <typeinfo>

#include <boost/dll/shared_library.hpp>

#include "fuzz_target.hpp"
#include "haptic/own_scheduler.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/engine.hpp"
#include "haptic/errors.hpp"
#include "haptic/registry.hpp"
#include "haptic/scene.hpp"
#include "scripted_hd.h"

namespace haptic::plugins::phantom { const haptic::PluginDescriptor* descriptor(); }
namespace haptic::plugins::bullet { const haptic::PluginDescriptor* descriptor(); }
namespace haptic::plugins::none { const haptic::PluginDescriptor* descriptor(); }

namespace {

using haptic::fuzz::finding;
constexpr int kFrames = 300;

// The very file the plugin loads, so both see the same script.
struct ScriptedHd {
  boost::dll::shared_library lib{HAPTIC_FUZZ_SCRIPTED_HD};
  decltype(&scripted_hd_begin) begin = &lib.get<decltype(scripted_hd_begin)>("scripted_hd_begin");
  decltype(&scripted_hd_servo_frame) servo_frame =
      &lib.get<decltype(scripted_hd_servo_frame)>("scripted_hd_servo_frame");
  decltype(&scripted_hd_report) report_fn = &lib.get<decltype(scripted_hd_report)>("scripted_hd_report");
  ScriptedHdReport report() const {
    ScriptedHdReport r;
    report_fn(&r);
    return r;
  }
};

const haptic::Scene& scene() {
  static const haptic::Scene s = [] {
    const std::string overrides[] = {"device.plugin=phantom",
                                     std::string("device.library=") + HAPTIC_FUZZ_SCRIPTED_HD};
    return haptic::load_scene(std::filesystem::path(HAPTIC_FUZZ_SOURCE_DIR) / "scenes/flat_wall.json",
                              overrides);
  }();
  return s;
}

bool servo_tick(void* engine) noexcept { return static_cast<haptic::Engine*>(engine)->tick(1e-3); }

void check_closed(const ScriptedHdReport& r, const char* after) {
  if (r.device_open) finding(std::string("the device is still open after ") + after);
  if (r.force_output) finding(std::string("force output is still on after ") + after);
  if (r.callbacks_scheduled) finding(std::string("a callback is still scheduled after ") + after);
  if (r.misuse[0]) finding(std::string("API misuse: ") + r.misuse);
}

void run(const ScriptedHd& hd, haptic::Engine& engine) {
  bool stopped = false;
  for (int frame = 0; frame < kFrames; ++frame) {
    const int ran = hd.servo_frame();
    const ScriptedHdReport r = hd.report();
    if (r.misuse[0]) finding(std::string("API misuse: ") + r.misuse);
    if (ran == 0) break;
    if (r.frame_force_set) {
      const haptic::DeviceInfo& info = engine.device().info();
      const Eigen::Vector3d f(r.frame_force_N[0], r.frame_force_N[1], r.frame_force_N[2]);
      const Eigen::Vector3d p = Eigen::Vector3d(r.frame_position_mm[0], r.frame_position_mm[1],
                                                r.frame_position_mm[2]) * 1e-3;
      const double margin = engine.safety().options().workspace_margin_m;
      const bool outside = !p.allFinite() ||
                           (p.array() < info.workspace_min_m.array() - margin).any() ||
                           (p.array() > info.workspace_max_m.array() + margin).any();
      const std::string at = " (frame " + std::to_string(frame) + ")";
      if (!f.allFinite()) finding("a non-finite force reached the HD" + at);
      if (f.norm() > info.max_force_N * (1 + 1e-12))
        finding("a force of " + std::to_string(f.norm()) + " N reached a device of peak " +
                std::to_string(info.max_force_N) + " N" + at);
      if (!f.isZero(0.0)) {
        if (r.frame_poisoned) finding("a force was sent in a frame with a poisoned reading" + at);
        if (stopped) finding("a force was sent after the engine had stopped" + at);
        if (outside) finding("a force was sent with the handle outside the workspace" + at);
      }
    }
    if (!engine.running()) {
      if (engine.fault().empty()) finding("the engine stopped without saying why");
      stopped = true;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Never unloaded: its state must outlive the plugin's last call at exit.
  static const ScriptedHd& hd = [] () -> const ScriptedHd& {
    // The plugin's warnings (a refused rate, an unreported serial number)
    // would flood the log; findings go to stderr itself, not std::cerr.
    if (!std::getenv("HAPTIC_FUZZ_VERBOSE")) std::cerr.rdbuf(nullptr);
    return *new ScriptedHd;
  }();
  hd.begin(data, size);
  try {
    haptic::PluginRegistry registry(std::vector<std::filesystem::path>{});
    registry.register_static(&haptic::plugins::phantom::descriptor);
    registry.register_static(&haptic::plugins::bullet::descriptor);
    registry.register_static(&haptic::plugins::none::descriptor);
    auto engine = haptic::build_engine(scene(), registry);
    try {
      engine->start();
    } catch (const haptic::DeviceError&) {
      check_closed(hd.report(), "a failed open");
      return 0;
    }
    try {
      engine->device().own_scheduler()->start_scheduler(&servo_tick, engine.get());
    } catch (const haptic::DeviceError&) {
      engine->stop();
      check_closed(hd.report(), "a failed hdScheduleAsynchronous");
      return 0;
    }
    run(hd, *engine);
    engine->device().own_scheduler()->stop_scheduler();
    engine->stop();
    check_closed(hd.report(), "stop()");
  } catch (const std::exception& e) {
    finding(std::string("an exception escaped: ") + typeid(e).name() + ": " + e.what());
  }
  return 0;
}
