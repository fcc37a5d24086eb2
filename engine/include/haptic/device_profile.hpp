#pragma once
// The keys every device plugin accepts: a device profile from devices/*.json
// (the physical facts of one device model) merged into the scene's device
// section. Shared by all device plugins, so a scene written for the simulated
// device runs on the real one with only "plugin" changed.
#include <span>

#include <boost/config.hpp>

#include "haptic/config.hpp"
#include "haptic/device.hpp"

namespace haptic {

// model, dof, rate, encoder_resolution, damping, mass, friction, max_force,
// continuous_force, delay_samples.
BOOST_SYMBOL_VISIBLE std::span<const ConfigKey> device_profile_keys();

// DeviceInfo from a validated device configuration (profile keys in SI).
BOOST_SYMBOL_VISIBLE DeviceInfo device_info_from_config(const Config& config);

}  // namespace haptic
