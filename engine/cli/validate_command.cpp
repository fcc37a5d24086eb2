// haptic validate SCENE: parse, resolve and build every plugin instance
// without starting the device; a summary, or the first error and exit 1.
#include <cmath>
#include <cstdio>

#include "command.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/simulation.hpp"

namespace haptic::cli {
namespace {

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check a scene and print what it resolves to");
  auto options = std::make_shared<SceneOptions>();
  add_scene_options(*cmd, *options);
  cmd->callback([options] {
    const Scene scene = load(*options);
    auto rig = build_rig(scene, registry(*options));
    std::printf("%s: ok\n", options->scene.c_str());
    std::printf("  name        %s\n", scene.name.c_str());
    std::printf("  duration    %g s\n", scene.duration_s);
    for (std::size_t i = 0; i < rig->size(); ++i) {
      const SceneDevice& one = scene.devices[i];
      const DeviceInfo& d = rig->engine(i).device().info();
      if (rig->size() > 1) std::printf("  device %s:\n", rig->name(i).c_str());
      std::printf("  device      %s (%s): %d DoF, %g Hz, encoder %g mm, max %g N, continuous %g N",
                  one.device.plugin.c_str(), d.model.c_str(), d.dof, d.rate_hz,
                  d.encoder_resolution_m * 1e3, d.max_force_N, d.continuous_force_N);
      if (std::isfinite(d.damping_N_s_per_m))
        std::printf(", b_m %g N*s/m (k_p = 2 b_m/T = %g N/mm)", d.damping_N_s_per_m,
                    2.0 * d.damping_N_s_per_m * d.rate_hz / 1000.0);
      std::printf("\n  stabilizer  %s\n", one.stabilizer.plugin.c_str());
      if (const Simulation* sim = rig->engine(i).device().simulation(); sim && !sim->operator_description().type.empty())
        std::printf("  operator    \"%s\"\n", sim->operator_description().type.c_str());
    }
    std::printf("  collision   %s\n", scene.collision.plugin.c_str());
    std::printf("  objects     %zu\n", scene.objects.size());
    for (const auto& o : scene.objects)
      std::printf("    %-14s %-11s stiffness %g N/mm, damping %g N*s/m\n", o.name.c_str(),
                  shape_name(o.shape), o.material.stiffness_N_per_m / 1000.0,
                  o.material.damping_N_s_per_m);
    // A population sample is printed whole: a plain hand section to paste into a scene.
    if (options->operator_sample > 0)
      if (const Simulation* sim = rig->engine(0).device().simulation())
        std::printf("  operator sample %d:\n%s\n", options->operator_sample,
                    sim->operator_description().section.dump(2).c_str());
  });
}

const CommandRegistration registration{&setup};

}  // namespace
}  // namespace haptic::cli
