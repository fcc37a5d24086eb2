#pragma once
// Device profiles (devices/*.json) merged into a scene's device sections
// (internal; find_device_profile in scene.hpp is the public lookup).
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace haptic::scene_files {

// Puts the named profile's keys under the scene's "device" section and each
// of its "devices"' device sections; a section's own keys win.
void merge_profiles(nlohmann::json& document, const std::string& file, const std::filesystem::path& scene_dir);

}  // namespace haptic::scene_files
