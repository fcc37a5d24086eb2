#pragma once
// What the two vendor-library boundary targets share (hd_boundary,
// dhd_boundary): the flat-wall scene on the device plugin under test, its
// engine, and the invariants every servo frame keeps whatever the scripted
// library answered: the force set is finite and within the device's peak,
// and it is zero in a frame that handed out a poisoned reading, after the
// engine stopped, and with the handle outside the workspace. A broken one
// is a finding.
#include <memory>
#include <string>

#include <Eigen/Core>

#include "haptic/engine.hpp"
#include "haptic/plugin.hpp"
#include "haptic/scene.hpp"
#include "scripted_frame.h"

namespace haptic::fuzz {

// scenes/flat_wall.json on the `plugin` device plugin, which loads the
// scripted library at `library`.
Scene flat_wall_on(const std::string& plugin, const std::string& library);

// The engine of `scene`, its plugins linked in: `device`, bullet, none.
std::unique_ptr<Engine> boundary_engine(const Scene& scene, const PluginDescriptor* (*device)());

// Starts `engine`; false when the device refused (a DeviceError, noted):
// a fine answer to a broken library.
bool started(Engine& engine);

// The plugins' startup lines and warnings would flood the log: std::cerr is
// muted unless HAPTIC_FUZZ_VERBOSE is set (findings go to stderr itself).
void mute_plugin_messages();

// One servo frame as the scripted library saw it, in the engine's frame and SI.
struct ServoFrame {
  bool force_set = false;  // the plugin commanded a force in this frame
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  bool poisoned = false;   // a non-finite reading or an error before the force was set
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // the position handed out
};

// `frame` in the engine's axes and SI: `axes` maps the library's axes to the
// engine's, `metres_per_unit` its position unit to m (forces are in N in both).
ServoFrame engine_frame(const ScriptedFrame& frame, const Eigen::Matrix3d& axes, double metres_per_unit);

class ServoFrameChecker {
 public:
  // Checks `f`, then notes whether the engine is still running (a stopped
  // engine must have said why).
  void after_frame(const ServoFrame& f, Engine& engine);

 private:
  bool stopped_ = false;
  int frame_ = 0;
};

}  // namespace haptic::fuzz
