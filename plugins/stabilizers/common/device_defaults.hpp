#pragma once
// Defaults a stabilizer derives from the device it serves (PluginContext::
// device), never from a particular device model. Every function that needs a
// device fact it cannot have throws SceneError naming the configuration key.
#include <string>

#include "haptic/plugin.hpp"

namespace haptic::plugins::stabilizers {

// "scenes/a.json: stabilizer.kv", for messages.
std::string key_where(const PluginContext& ctx, const char* key);

// The device, or SceneError saying that `key` = "auto" needs one.
const DeviceInfo& require_device(const PluginContext& ctx, const char* key);

// Sample period T = 1/rate, s.
double sample_period_s(const DeviceInfo& device);

// T + 2*tau with tau = delay_samples*T: the period that replaces T in
// Colgate's passivity bounds when the force path is delayed, s.
double effective_period_s(const DeviceInfo& device);

// Physical damping b_m of the device, or SceneError naming `key` and saying
// to set it or the device's damping.
double require_damping(const PluginContext& ctx, const char* key);

// Critical stiffness k_p = 2*b_m/(T + 2*tau) (seed eq. 1, Colgate & Brown),
// N/m. SceneError naming `key` when b_m is unknown.
double critical_stiffness(const PluginContext& ctx, const char* key);

// The configured value of a quantity key, or `fallback()` when it is "auto"
// (reported to ctx.derived, so that `haptic validate` shows what runs).
template <class F>
double number_or_auto(const PluginContext& ctx, const char* key, F&& fallback) {
  if (ctx.config != nullptr && ctx.config->has(key)) return ctx.config->number(key);
  const double value = fallback();
  if (ctx.derived != nullptr) (*ctx.derived)[key] = value;
  return value;
}

}  // namespace haptic::plugins::stabilizers
