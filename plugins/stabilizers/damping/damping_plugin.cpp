// Plugin "damping": the plain spring plus a fixed virtual damping B.
#include <array>

#include "common/device_defaults.hpp"
#include "damping_stabilizer.hpp"
#include "haptic/plugin.hpp"

namespace haptic::plugins::damping {
namespace {

constexpr std::array kKeys{
    ConfigKey{"damping", ConfigType::quantity, "N*s/m", "auto",
              "virtual damping B added to the material's; auto = the device's physical damping b_m "
              "(doubles what the hand feels; seed I: fixed damping shifts the stable range)",
              0.0, 1e6},
};

std::unique_ptr<Stabilizer> create(const PluginContext& ctx) {
  const double b = stabilizers::number_or_auto(ctx, "damping",
                                               [&] { return stabilizers::require_damping(ctx, "damping"); });
  return std::make_unique<DampingStabilizer>(b);
}

}  // namespace

const PluginDescriptor* descriptor() {
  static const PluginDescriptor d{kPluginAbiVersion, PluginKind::stabilizer, "damping", "0.1.0",
                                  "plain spring plus a fixed virtual damping B along each contact normal",
                                  kKeys.data(), kKeys.size(), nullptr, nullptr, &create};
  return &d;
}

}  // namespace haptic::plugins::damping

HAPTIC_EXPORT_PLUGIN(haptic::plugins::damping::descriptor)
