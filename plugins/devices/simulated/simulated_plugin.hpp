#pragma once
// The `simulated` device plugin: its own configuration keys (beside the
// device profile keys every device accepts) and its factory.
#include <memory>
#include <span>

#include "haptic/config.hpp"
#include "haptic/plugin.hpp"
#include "simulated_device.hpp"

namespace haptic::plugins::simulated {

const haptic::PluginDescriptor* descriptor();

// The plugin's own keys, fault injection (the registry adds the core's
// device profile and simulation keys, haptic/device_profile.hpp).
std::span<const haptic::ConfigKey> plugin_keys();

// Builds the device from a validated configuration (profile + plugin keys),
// without an operator (Simulation::set_operator gives it one). Throws
// SceneError naming the key.
std::unique_ptr<SimulatedDevice> make_simulated_device(const haptic::PluginContext& context);

}  // namespace haptic::plugins::simulated
