#include "simulated_plugin.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "haptic/device_profile.hpp"
#include "haptic/errors.hpp"

namespace haptic::plugins::simulated {
namespace {

using haptic::ConfigKey;
using haptic::ConfigType;

constexpr double kNever = std::numeric_limits<double>::infinity();
constexpr std::array kKeys{
    // Fault injection, for tests of the engine's safety layer on this device.
    ConfigKey{"fault_nan_position_at", ConfigType::quantity, "s", "inf",
              "fault injection: from this device time on, read() reports a NaN position", 0.0, kNever},
    ConfigKey{"fault_freeze_at", ConfigType::quantity, "s", "inf",
              "fault injection: from this device time on, the time stamp stops (a stuck device)", 0.0, kNever},
    ConfigKey{"fault_slow_write_at", ConfigType::quantity, "s", "inf",
              "fault injection: from this device time on, write() blocks (an overrun burst)", 0.0, kNever},
    ConfigKey{"fault_slow_write_for", ConfigType::quantity, "s", "0 s",
              "fault injection: how long (device time) write() blocks", 0.0, kNever},
    ConfigKey{"fault_slow_write", ConfigType::quantity, "s", "0 s",
              "fault injection: how long each blocked write() takes (wall time)", 0.0, 1.0},
};

std::unique_ptr<haptic::Device> create(const haptic::PluginContext& context) {
  return make_simulated_device(context);
}

}  // namespace

std::span<const ConfigKey> plugin_keys() { return kKeys; }

std::unique_ptr<SimulatedDevice> make_simulated_device(const haptic::PluginContext& context) {
  if (context.config == nullptr) throw haptic::DeviceError("simulated device: no configuration");
  const haptic::Config& c = *context.config;
  SimulatedDeviceParams p;
  p.info = haptic::device_info_from_config(c);
  const auto need = [&](const char* key, double v) {
    if (std::isnan(v))
      throw haptic::SceneError(c.where() + "." + key +
                               ": the simulated device needs a number here (its physics uses it); "
                               "give one or name a profile that does");
  };
  need("mass", p.info.mass_kg);
  need("damping", p.info.damping_N_s_per_m);
  need("friction", p.info.friction_N);
  p.initial_position_m = c.vector("initial_position");
  p.initial_velocity_m_per_s = c.vector("initial_velocity");
  p.substeps = static_cast<int>(c.integer("substeps"));
  p.thermal_time_constant_s = c.number("thermal_time_constant");
  p.velocity_cutoff_Hz = c.number("velocity_filter");
  p.fault_nan_position_at_s = c.number("fault_nan_position_at");
  p.fault_freeze_at_s = c.number("fault_freeze_at");
  p.fault_slow_write_at_s = c.number("fault_slow_write_at");
  p.fault_slow_write_for_s = c.number("fault_slow_write_for");
  p.fault_slow_write_us = c.number("fault_slow_write") * 1e6;
  // The operator comes later, through the device's Simulation (set_operator).
  return std::make_unique<SimulatedDevice>(p, nullptr, context.seed);
}

const haptic::PluginDescriptor* descriptor() {
  static const haptic::PluginDescriptor d{
      haptic::kPluginAbiVersion,
      haptic::PluginKind::device,
      "simulated",
      "0.1.0",
      "simulated impedance device: exact mass-damper, stick/slip friction, ZOH, delay, encoder, "
      "saturation, thermal limit; operators",
      kKeys.data(),
      kKeys.size(),
      &create,
      nullptr,
      nullptr};
  return &d;
}

}  // namespace haptic::plugins::simulated

HAPTIC_EXPORT_PLUGIN(haptic::plugins::simulated::descriptor)
