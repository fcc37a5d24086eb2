#include "common/device_defaults.hpp"

#include <cmath>

#include "haptic/errors.hpp"

namespace haptic::plugins::stabilizers {

std::string key_where(const PluginContext& ctx, const char* key) {
  const std::string where = ctx.config != nullptr ? ctx.config->where() : std::string("stabilizer");
  return where + "." + key;
}

const DeviceInfo& require_device(const PluginContext& ctx, const char* key) {
  if (ctx.device == nullptr)
    throw SceneError(key_where(ctx, key) +
                     ": \"auto\" is derived from the device, but no device was given; set " + key +
                     " explicitly");
  return *ctx.device;
}

double sample_period_s(const DeviceInfo& device) { return 1.0 / device.rate_hz; }

double effective_period_s(const DeviceInfo& device) {
  const double T = sample_period_s(device);
  return T + 2.0 * device.delay_samples * T;
}

double require_damping(const PluginContext& ctx, const char* key) {
  const DeviceInfo& device = require_device(ctx, key);
  if (!std::isfinite(device.damping_N_s_per_m))
    throw SceneError(key_where(ctx, key) + ": \"auto\" needs the physical damping b_m of the device \"" +
                     device.model + "\", which its profile leaves unknown; set " + key +
                     " or the device's damping (e.g. \"damping\": \"0.5 N*s/m\")");
  return device.damping_N_s_per_m;
}

double critical_stiffness(const PluginContext& ctx, const char* key) {
  const double b_m = require_damping(ctx, key);
  return 2.0 * b_m / effective_period_s(*ctx.device);
}

}  // namespace haptic::plugins::stabilizers
