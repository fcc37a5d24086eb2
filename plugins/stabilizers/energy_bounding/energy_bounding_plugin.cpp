// Plugin "energy_bounding": Kim & Ryu's energy-bounding algorithm.
#include <array>

#include "common/device_defaults.hpp"
#include "energy_bounding_stabilizer.hpp"
#include "haptic/plugin.hpp"

namespace haptic::plugins::energy_bounding {
namespace {

constexpr std::array kKeys{
    ConfigKey{"device_damping", ConfigType::quantity, "N*s/m", "auto",
              "b_m credited to the reservoir; auto = the device's physical damping (Kim & Ryu 2004)", 1e-9,
              1e6},
    ConfigKey{"max_reservoir", ConfigType::quantity, "J", "auto",
              "reservoir cap; auto = max_force^2*T/(4*b_m), the energy that lets the bound reach the "
              "device's peak force (choice)",
              1e-12, 1e6},
};

std::unique_ptr<Stabilizer> create(const PluginContext& ctx) {
  using namespace stabilizers;
  EnergyBoundingParameters p;
  p.device_damping_N_s_per_m =
      number_or_auto(ctx, "device_damping", [&] { return require_damping(ctx, "device_damping"); });
  p.max_reservoir_J = number_or_auto(ctx, "max_reservoir", [&] {
    const DeviceInfo& dev = require_device(ctx, "max_reservoir");
    const double f = dev.max_force_N > 0.0 ? dev.max_force_N : 10.0;
    return f * f * sample_period_s(dev) / (4.0 * p.device_damping_N_s_per_m);
  });
  return std::make_unique<EnergyBoundingStabilizer>(p);
}

}  // namespace

const PluginDescriptor* descriptor() {
  static const PluginDescriptor d{kPluginAbiVersion, PluginKind::stabilizer, "energy_bounding", "0.1.0",
                                  "energy bounding: force limited by a reservoir filled by the device's damping",
                                  kKeys.data(), kKeys.size(), nullptr, nullptr, &create};
  return &d;
}

}  // namespace haptic::plugins::energy_bounding

HAPTIC_EXPORT_PLUGIN(haptic::plugins::energy_bounding::descriptor)
