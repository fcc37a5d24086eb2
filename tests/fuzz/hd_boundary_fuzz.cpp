// The OpenHaptics boundary: the phantom plugin driven by a libHD.so whose
// every answer comes from the input (scripted_hd/), its OpenHaptics release
// (HD_VERSION) included. The flat-wall scene runs on it through the engine
// for up to 300 servo frames. Whatever the HD says,
//  - open() either succeeds or throws DeviceError (a release the plugin does
//    not support among the reasons), and a failed open leaves the device
//    closed with forces off;
//  - every frame keeps vendor_boundary.hpp's invariants (a frame that
//    handed out a non-finite position or velocity, or an error code, before
//    its force was set, sets zero force);
//  - the plugin never misuses the API (a force outside a frame, a callback
//    left scheduled at hdDisableDevice, ...);
//  - after stop() the device is closed, the scheduler stopped, forces off.
#include <string>
#include <typeinfo>

#include <boost/dll/shared_library.hpp>

#include "fuzz_target.hpp"
#include "haptic/own_scheduler.hpp"
#include "haptic/errors.hpp"
#include "scripted_hd.h"
#include "vendor_boundary.hpp"

namespace haptic::plugins::phantom { const haptic::PluginDescriptor* descriptor(); }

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

bool servo_tick(void* engine) noexcept { return static_cast<haptic::Engine*>(engine)->tick(1e-3); }

void check_closed(const ScriptedHdReport& r, const char* after) {
  if (r.device_open) finding(std::string("the device is still open after ") + after);
  if (r.force_output) finding(std::string("force output is still on after ") + after);
  if (r.callbacks_scheduled) finding(std::string("a callback is still scheduled after ") + after);
  if (r.misuse[0]) finding(std::string("API misuse: ") + r.misuse);
}

void run(const ScriptedHd& hd, haptic::Engine& engine) {
  haptic::fuzz::ServoFrameChecker checker;
  for (int frame = 0; frame < kFrames; ++frame) {
    const int ran = hd.servo_frame();
    const ScriptedHdReport r = hd.report();
    if (r.misuse[0]) finding(std::string("API misuse: ") + r.misuse);
    if (ran == 0) break;
    // The HD's axes are the engine's; its positions are in mm.
    checker.after_frame(haptic::fuzz::engine_frame(r.frame, Eigen::Matrix3d::Identity(), 1e-3), engine);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Never unloaded: its state must outlive the plugin's last call at exit.
  static const ScriptedHd& hd = []() -> const ScriptedHd& {
    haptic::fuzz::mute_plugin_messages();
    return *new ScriptedHd;
  }();
  static const haptic::Scene scene = haptic::fuzz::flat_wall_on("phantom", HAPTIC_FUZZ_SCRIPTED_HD);
  hd.begin(data, size);
  try {
    auto engine = haptic::fuzz::boundary_engine(scene, &haptic::plugins::phantom::descriptor);
    if (!haptic::fuzz::started(*engine)) {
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
    if (!engine->fault().empty()) haptic::fuzz::note("stopped: " + engine->fault());
    engine->device().own_scheduler()->stop_scheduler();
    engine->stop();
    check_closed(hd.report(), "stop()");
  } catch (const std::exception& e) {
    finding(std::string("an exception escaped: ") + typeid(e).name() + ": " + e.what());
  }
  return 0;
}
