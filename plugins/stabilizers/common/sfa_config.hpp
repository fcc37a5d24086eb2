#pragma once
// Configuration keys of the sfa and extended_sfa plugins and the factory
// that turns a validated section plus the device into SfaParameters.
#include <span>

#include "common/sfa_parameters.hpp"
#include "haptic/plugin.hpp"

namespace haptic::plugins::stabilizers {

std::span<const ConfigKey> sfa_keys();
// sfa_keys() plus free_space_time.
std::span<const ConfigKey> extended_sfa_keys();

// Resolves the "auto" keys from ctx.device; throws SceneError naming the key.
SfaParameters sfa_parameters(const PluginContext& ctx, bool extended);

}  // namespace haptic::plugins::stabilizers
