#pragma once
// The keys every device plugin accepts: a device profile from devices/*.json
// (the physical facts of one device model) merged into the scene's device
// section, and the simulated device's start and integration keys. Shared by
// all device plugins, so a scene written for the simulated device runs on
// the real one with only "plugin" changed.
#include <span>
#include <vector>

#include <boost/config.hpp>

#include "haptic/config.hpp"
#include "haptic/device.hpp"

namespace haptic {

// model, dof, rate, encoder_resolution, damping, mass, friction, max_force,
// continuous_force, delay_samples.
BOOST_SYMBOL_VISIBLE std::span<const ConfigKey> device_profile_keys();

// initial_position, initial_velocity, substeps, thermal_time_constant,
// velocity_filter: how the simulated device starts and integrates its
// physics. Every device plugin accepts them (a real device ignores them),
// so that one list serves every device.
BOOST_SYMBOL_VISIBLE std::span<const ConfigKey> device_simulation_keys();

// Every key a device plugin accepts: the profile keys, the simulation keys,
// then the plugin's own `own` keys (what the registry validates against).
BOOST_SYMBOL_VISIBLE std::vector<ConfigKey> device_keys(std::span<const ConfigKey> own);

// DeviceInfo from a validated device configuration (profile keys in SI).
// `derived` (PluginContext::derived) gets what each "auto" key stands for:
// NaN for an unknown damping, mass or friction, max_force for the
// continuous force, inf extents for an unbounded workspace.
BOOST_SYMBOL_VISIBLE DeviceInfo device_info_from_config(const Config& config, nlohmann::json* derived = nullptr);

}  // namespace haptic
