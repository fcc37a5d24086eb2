#pragma once
// --set PATH=VALUE overrides of a scene document (internal; apply_override
// in scene.hpp is the public one).
#include <string>

namespace haptic::scene_files {

// device.profile or devices.N.device.profile: applied before the profiles
// merge, every other override after it (so that it beats the profile).
bool is_profile_override(const std::string& assignment);

}  // namespace haptic::scene_files
