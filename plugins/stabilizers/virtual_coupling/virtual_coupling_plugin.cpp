// Plugin "virtual_coupling": spring-damper to a tool the VE constrains, with
// the coupling derived from the device's passivity bound.
#include <array>
#include <sstream>

#include "common/device_defaults.hpp"
#include "haptic/errors.hpp"
#include "haptic/plugin.hpp"
#include "virtual_coupling_stabilizer.hpp"

namespace haptic::plugins::virtual_coupling {
namespace {

constexpr std::array kKeys{
    ConfigKey{"coupling_damping", ConfigType::quantity, "N*s/m", "auto",
              "coupling damper b_c; auto = 0.2*b_m of the device (leaves 80% of b_m for k_c)", 0.0, 1e6},
    ConfigKey{"coupling_stiffness", ConfigType::quantity, "N/m", "auto",
              "coupling spring k_c; auto = stiffness_margin*2*(b_m - b_c)/(T + 2*delay) "
              "(Colgate 1995, Adams & Hannaford 1999)",
              1e-9, 1e12},
    ConfigKey{"stiffness_margin", ConfigType::quantity, "1", "0.9",
              "fraction of the passivity bound used by auto coupling_stiffness (choice: 10% margin)", 1e-3, 1.0},
    ConfigKey{"tool_mass", ConfigType::quantity, "kg", "0 kg",
              "mass of the simulated tool; 0 = massless, quasi-static tool (choice)", 0.0, 100.0},
};

std::unique_ptr<Stabilizer> create(const PluginContext& ctx) {
  using namespace stabilizers;
  CouplingParameters p;
  p.damping_N_s_per_m = number_or_auto(ctx, "coupling_damping",
                                       [&] { return 0.2 * require_damping(ctx, "coupling_damping"); });
  p.stiffness_N_per_m = number_or_auto(ctx, "coupling_stiffness", [&] {
    const double b_m = require_damping(ctx, "coupling_stiffness");
    const double margin = ctx.config->number("stiffness_margin");
    if (!(p.damping_N_s_per_m < b_m)) {
      std::ostringstream s;
      s << key_where(ctx, "coupling_damping") << ": must be below the device's damping b_m = " << b_m
        << " N*s/m for \"auto\" coupling_stiffness (k_c <= 2*(b_m - b_c)/T), found "
        << p.damping_N_s_per_m << " N*s/m; lower it or set coupling_stiffness";
      throw SceneError(s.str());
    }
    return margin * 2.0 * (b_m - p.damping_N_s_per_m) / effective_period_s(*ctx.device);
  });
  p.tool_mass_kg = ctx.config->number("tool_mass");
  return std::make_unique<VirtualCouplingStabilizer>(p);
}

}  // namespace

const PluginDescriptor* descriptor() {
  static const PluginDescriptor d{kPluginAbiVersion, PluginKind::stabilizer, "virtual_coupling", "0.1.0",
                                  "spring-damper coupling to a simulated tool constrained by the VE",
                                  kKeys.data(), kKeys.size(), nullptr, nullptr, &create};
  return &d;
}

}  // namespace haptic::plugins::virtual_coupling

HAPTIC_EXPORT_PLUGIN(haptic::plugins::virtual_coupling::descriptor)
