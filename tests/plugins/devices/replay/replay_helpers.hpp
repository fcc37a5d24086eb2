#pragma once
// Builds replay devices for tests the way the registry would (the device
// section validated against the profile keys plus the plugin's keys), and
// writes small CSV logs into a per-test temporary folder.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "haptic/config.hpp"
#include "haptic/device_profile.hpp"
#include "replay_plugin.hpp"

namespace haptic::test::replay {

using haptic::plugins::replay::ReplayDevice;

// A folder of its own per test case and process (ctest runs cases in parallel).
inline std::filesystem::path temp_dir(const std::string& test) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("haptic_replay_" + test + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

inline Config validate_device(nlohmann::json section) {
  if (!section.contains("max_force")) section["max_force"] = "10 N";  // a required profile key
  const auto keys = device_keys(haptic::plugins::replay::plugin_keys());
  return validate_config(section, keys.data(), keys.size(), "test.json: device", "plugin \"replay\"");
}

inline std::unique_ptr<ReplayDevice> make_device(const nlohmann::json& section,
                                                 const std::filesystem::path& scene_dir = {}) {
  const Config config = validate_device(section);
  PluginContext context;
  context.config = &config;
  context.scene_dir = scene_dir;
  auto device = haptic::plugins::replay::make_replay_device(context);
  device->open();
  device->enable_forces();
  return device;
}

}  // namespace haptic::test::replay
