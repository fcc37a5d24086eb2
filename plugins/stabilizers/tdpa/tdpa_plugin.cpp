// Plugin "tdpa": one-port passivity observer and series passivity controller.
#include <array>
#include <cmath>

#include "common/device_defaults.hpp"
#include "haptic/errors.hpp"
#include "haptic/plugin.hpp"
#include "tdpa_stabilizer.hpp"

namespace haptic::plugins::tdpa {
namespace {

constexpr std::array kKeys{
    ConfigKey{"controller", ConfigType::string, "", "predictive",
              "reactive = alpha from the observed deficit (Ryu et al. 2004); predictive = also pays for "
              "the energy the VE force would release over the next sample (choice)",
              -1e300, 1e300, "predictive|reactive"},
    ConfigKey{"velocity_floor", ConfigType::quantity, "m/s", "auto",
              "v_min under v^2 in alpha; auto = one encoder count per sample of the device "
              "(quantized velocity steps), 1 mm/s without an encoder",
              1e-9, 100.0},
    ConfigKey{"max_damping", ConfigType::quantity, "N*s/m", "auto",
              "largest alpha; auto = m/T of the device (half the explicit-damper limit 2m/T)", 0.0, 1e6},
    ConfigKey{"reset_in_free_space", ConfigType::boolean, "", "true",
              "drop a positive observed energy when no contact is left, so surplus from one contact "
              "cannot excuse activity on the next (choice); a negative E is always kept",
              -1e300, 1e300},
};

std::unique_ptr<Stabilizer> create(const PluginContext& ctx) {
  using namespace stabilizers;
  TdpaParameters p;
  p.predictive = ctx.config->string("controller") == "predictive";
  p.velocity_floor_m_per_s = number_or_auto(ctx, "velocity_floor", [&] {
    const DeviceInfo& dev = require_device(ctx, "velocity_floor");
    return dev.encoder_resolution_m > 0.0 ? dev.encoder_resolution_m * dev.rate_hz : 1e-3;
  });
  p.max_damping_N_s_per_m = number_or_auto(ctx, "max_damping", [&] {
    const DeviceInfo& dev = require_device(ctx, "max_damping");
    if (!std::isfinite(dev.mass_kg))
      throw SceneError(key_where(ctx, "max_damping") + ": \"auto\" needs the apparent mass of the device \"" +
                       dev.model + "\", which its profile leaves unknown; set max_damping or the device's mass");
    return dev.mass_kg / sample_period_s(dev);
  });
  p.reset_in_free_space = ctx.config->boolean("reset_in_free_space");
  return std::make_unique<TdpaStabilizer>(p);
}

}  // namespace

const PluginDescriptor* descriptor() {
  static const PluginDescriptor d{kPluginAbiVersion, PluginKind::stabilizer, "tdpa", "0.1.0",
                                  "time-domain passivity observer and series passivity controller",
                                  kKeys.data(), kKeys.size(), nullptr, nullptr, &create};
  return &d;
}

}  // namespace haptic::plugins::tdpa

HAPTIC_EXPORT_PLUGIN(haptic::plugins::tdpa::descriptor)
