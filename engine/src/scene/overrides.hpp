#pragma once
// --set PATH=VALUE overrides of a scene document (internal; apply_override
// in scene.hpp is the public one).
#include <optional>
#include <string>
#include <string_view>

#include "haptic/config.hpp"

namespace haptic::scene_files {

// The scene's own keys a --set path names: top level ("duration"), and those
// of an entry of "devices" ("seed"); none for anything else.
std::optional<ConfigKey> top_level_key(std::string_view path);
std::optional<ConfigKey> device_entry_key(std::string_view path);

// device.profile or devices.N.device.profile: applied before the profiles
// merge, every other override after it (so that it beats the profile).
bool is_profile_override(const std::string& assignment);

}  // namespace haptic::scene_files
