// The Force Dimension boundary: the forcedimension plugin driven by a
// libdhd.so whose every answer comes from the input (scripted_dhd/), the SDK
// release included. The flat-wall scene runs on it through the engine for up
// to 300 servo ticks (the DHD has no scheduler: the harness ticks the
// engine, as its real-time loop would). Whatever the DHD says,
//  - open() either succeeds or throws DeviceError (a release the plugin does
//    not support among the reasons), and a failed open leaves the device
//    closed with forces off;
//  - every tick keeps vendor_boundary.hpp's invariants (a tick that
//    handed out a non-finite position or velocity, a failed call or a status
//    without FORCE before its force was set sends zero force);
//  - dhdGetStatus's whole array fits the plugin's buffer, whatever the
//    release (an overrun is an ASan report);
//  - the plugin never misuses the API (an ID dhdOpen did not return, the
//    watchdog outside expert mode, ...) and never leaves expert mode on;
//  - after stop() the device is closed and its forces off.
#include <string>
#include <typeinfo>

#include <boost/dll/shared_library.hpp>

#include "fuzz_target.hpp"
#include "haptic/simulator.hpp"
#include "scripted_dhd.h"
#include "vendor_boundary.hpp"

namespace haptic::plugins::forcedimension { const haptic::PluginDescriptor* descriptor(); }

namespace {

using haptic::fuzz::finding;
constexpr int kTicks = 300;
constexpr double kPeriod_s = 1e-3;
// DHD (x toward the operator, y right, z up) to the engine's (x right, y up,
// z toward the user), written here rather than taken from the plugin.
const Eigen::Matrix3d kDhdToEngine = (Eigen::Matrix3d() << 0, 1, 0, 0, 0, 1, 1, 0, 0).finished();

// The very file the plugin loads, so both see the same script.
struct ScriptedDhd {
  boost::dll::shared_library lib{HAPTIC_FUZZ_SCRIPTED_DHD};
  decltype(&scripted_dhd_begin) begin = &lib.get<decltype(scripted_dhd_begin)>("scripted_dhd_begin");
  decltype(&scripted_dhd_begin_frame) begin_frame =
      &lib.get<decltype(scripted_dhd_begin_frame)>("scripted_dhd_begin_frame");
  decltype(&scripted_dhd_report) report_fn = &lib.get<decltype(scripted_dhd_report)>("scripted_dhd_report");
  ScriptedDhdReport report() const {
    ScriptedDhdReport r;
    report_fn(&r);
    return r;
  }
};

void check_closed(const ScriptedDhdReport& r, const char* after) {
  if (r.device_open) finding(std::string("the device is still open after ") + after);
  if (r.forces_enabled) finding(std::string("forces are still enabled after ") + after);
  if (r.expert_mode_left) finding(std::string("expert mode was left on after ") + after);
  if (r.misuse[0]) finding(std::string("API misuse: ") + r.misuse);
}

void run(const ScriptedDhd& dhd, haptic::Engine& engine) {
  haptic::fuzz::ServoFrameChecker checker;
  haptic::Simulator sim(engine);  // the engine's own loop, one servo period per scripted frame
  for (int tick = 0; tick < kTicks && engine.running(); ++tick) {
    dhd.begin_frame();
    sim.step(kPeriod_s);
    const ScriptedDhdReport r = dhd.report();
    if (r.misuse[0]) finding(std::string("API misuse: ") + r.misuse);
    if (r.expert_mode_left) finding("expert mode was left on in the servo loop");
    checker.after_frame(haptic::fuzz::engine_frame(r.frame, kDhdToEngine, 1.0), engine);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Never unloaded: its state must outlive the plugin's last call at exit.
  static const ScriptedDhd& dhd = []() -> const ScriptedDhd& {
    haptic::fuzz::mute_plugin_messages();
    return *new ScriptedDhd;
  }();
  static const haptic::Scene scene = haptic::fuzz::flat_wall_on("forcedimension", HAPTIC_FUZZ_SCRIPTED_DHD);
  dhd.begin(data, size);
  try {
    auto engine = haptic::fuzz::boundary_engine(scene, &haptic::plugins::forcedimension::descriptor);
    if (!haptic::fuzz::started(*engine)) {
      check_closed(dhd.report(), "a failed open");
      return 0;
    }
    run(dhd, *engine);
    if (!engine->fault().empty()) haptic::fuzz::note("stopped: " + engine->fault());
    engine->stop();
    check_closed(dhd.report(), "stop()");
  } catch (const std::exception& e) {
    finding(std::string("an exception escaped: ") + typeid(e).name() + ": " + e.what());
  }
  return 0;
}
