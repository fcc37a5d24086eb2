// The scene path, JSON text to running engine: load_scene either gives a
// scene or throws SceneError/UnitError; a scene either builds its engines
// (a haptic::Rig, one per device) with the project's plugins (linked in) or
// is refused with a haptic::Error; the rig runs 500 fast ticks on the
// simulated devices, and every force sent is finite and within its device's
// peak force. Any other exception is
// a finding: it would reach the user without the file, key or component.
#include <cmath>
#include <string>
#include <typeinfo>

#include "fuzz_target.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/simulator.hpp"
#include "haptic/engine.hpp"
#include "haptic/errors.hpp"
#include "haptic/registry.hpp"
#include "haptic/rig.hpp"
#include "haptic/scene.hpp"

#define HAPTIC_FUZZ_PLUGINS(X) \
  X(simulated) X(bullet) X(none) X(damping) X(sfa) X(extended_sfa) X(virtual_coupling) X(tdpa) X(energy_bounding)
#define HAPTIC_FUZZ_DECLARE(name) namespace haptic::plugins::name { const haptic::PluginDescriptor* descriptor(); }
HAPTIC_FUZZ_PLUGINS(HAPTIC_FUZZ_DECLARE)

namespace {

using haptic::fuzz::finding;
namespace fs = std::filesystem;

constexpr int kTicks = 500;
constexpr double kPeriod_s = 1e-3;

// The scratch scene's folder, with the project's small meshes beside it (the
// 4 MB sphere is left out: loading it would only slow the search down).
const fs::path& scene_file() {
  static const fs::path file = [] {
    const fs::path dir = haptic::fuzz::scratch_dir() / "scene";
    fs::create_directories(dir / "meshes");
    for (const char* mesh : {"scenes/meshes/torus.obj", "tests/fixtures/scenes/loader/meshes/tetra.obj"}) {
      const fs::path source = fs::path(HAPTIC_FUZZ_SOURCE_DIR) / mesh;
      fs::create_symlink(source, dir / "meshes" / source.filename());
    }
    return dir / "scene.json";
  }();
  return file;
}

void run(const haptic::Scene& loaded) {
  haptic::Scene scene = loaded;
  // Plugin files are the registry tests' business: a fuzzed scene must not
  // make this process load whatever libraries a path leads to.
  scene.plugin_paths.clear();
  haptic::PluginRegistry registry(std::vector<fs::path>{});
#define HAPTIC_FUZZ_REGISTER(name) registry.register_static(&haptic::plugins::name::descriptor);
  HAPTIC_FUZZ_PLUGINS(HAPTIC_FUZZ_REGISTER)

  std::unique_ptr<haptic::Simulator> sim;
  try {
    sim = std::make_unique<haptic::Simulator>(haptic::build_rig(scene, registry));
    sim->start();
  } catch (const haptic::Error& e) {
    haptic::fuzz::note(std::string("refused: ") + e.what());
    return;
  }
  haptic::Rig* rig = &sim->rig();
  for (int i = 0; i < kTicks; ++i) {
    if (!sim->step(kPeriod_s)) {
      if (rig->fault().empty()) finding("the engine stopped without saying why");
      haptic::fuzz::note("stopped at tick " + std::to_string(i) + ": " + rig->fault());
      break;
    }
    for (std::size_t d = 0; d < rig->size(); ++d) {
      const Eigen::Vector3d f = rig->engine(d).last().applied_force_N;
      const double peak_N = rig->engine(d).device().info().max_force_N;
      if (!f.allFinite()) finding("a non-finite force was sent to the device");
      if (f.norm() > peak_N * (1 + 1e-12))
        finding("a force of " + std::to_string(f.norm()) + " N was sent to a device of peak " +
                std::to_string(peak_N) + " N");
    }
  }
  haptic::fuzz::note("ran; last force " + std::to_string(rig->engine(0).last().applied_force_N.norm()) + " N");
  sim->finish();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  haptic::fuzz::write_file(scene_file(), data, size);
  try {
    haptic::Scene scene;
    try {
      scene = haptic::load_scene(scene_file());
    } catch (const haptic::Error& e) {
      if (!dynamic_cast<const haptic::SceneError*>(&e) && !dynamic_cast<const haptic::UnitError*>(&e))
        throw;
      haptic::fuzz::note(std::string("refused: ") + e.what());
      return 0;
    }
    run(scene);
  } catch (const haptic::Error& e) {
    finding(std::string("a haptic::Error escaped where it should have been handled: ") + e.what());
  } catch (const std::exception& e) {
    finding(std::string("an exception that is not the project's error: ") + typeid(e).name() + ": " + e.what());
  }
  return 0;
}
