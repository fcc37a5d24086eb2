#include "profiles.hpp"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <sstream>

#include <boost/dll/runtime_symbol_info.hpp>

#include "../schema/hints.hpp"
#include "document.hpp"
#include "haptic/errors.hpp"
#include "haptic/scene.hpp"

namespace haptic::scene_files {
namespace fs = std::filesystem;
using nlohmann::json;
using schema::fail;
using schema::found;
using schema::join;
using schema::Where;

namespace {

fs::path installed_devices_dir() {
  const fs::path library = boost::dll::this_line_location().string();
  return (library.parent_path() / HAPTIC_DATA_RELATIVE_TO_LIB / "devices").lexically_normal();
}

std::vector<fs::path> profile_candidates(const std::string& name, const fs::path& scene_dir) {
  const fs::path base = fs::absolute(scene_dir);
  std::vector<fs::path> out;
  auto add = [&](const fs::path& p) {
    const fs::path normal = fs::absolute(p).lexically_normal();
    if (std::find(out.begin(), out.end(), normal) == out.end()) out.push_back(normal);
  };
  if (name.find('/') != std::string::npos || name.ends_with(".json")) {
    const fs::path p(name);
    add(p.is_absolute() ? p : base / p);
    return out;
  }
  const std::string file = name + ".json";
  if (const char* env = std::getenv("HAPTIC_DEVICE_PATH")) {
    std::stringstream dirs(env);
    std::string dir;
    while (std::getline(dirs, dir, ':'))
      if (!dir.empty()) add(fs::path(dir) / file);
  }
  for (fs::path dir = base.lexically_normal();; dir = dir.parent_path()) {
    add(dir / "devices" / file);
    if (dir == dir.parent_path()) break;
  }
  add(installed_devices_dir() / file);
  add(fs::path(HAPTIC_SOURCE_DEVICES_DIR) / file);
  return out;
}

std::optional<fs::path> locate_profile(const std::string& name, const fs::path& scene_dir,
                                       std::string& message) {
  const auto candidates = profile_candidates(name, scene_dir);
  std::error_code ec;
  for (const auto& c : candidates)
    if (fs::is_regular_file(c, ec)) return c;
  std::vector<std::string> places;
  for (const auto& c : candidates) places.push_back(c.string());
  const bool by_name = name.find('/') == std::string::npos && !name.ends_with(".json");
  // The profiles that are there, for "did you mean": every NAME.json in the folders looked in.
  std::vector<std::string> known;
  if (by_name)
    for (const auto& c : candidates)
      for (const auto& entry : fs::directory_iterator(c.parent_path(), ec))
        if (entry.path().extension() == ".json") known.push_back(entry.path().stem().string());
  message = "cannot find device profile \"" + name + "\"" + schema::did_you_mean(name, known) +
            " (looked for: " + join(places) +
            (by_name ? "; $HAPTIC_DEVICE_PATH adds folders" : "") + ")";
  return std::nullopt;
}

// Puts the profile's keys under a device section (at `json_path` in the
// document: "device" or "devices.1.device"); the section's own keys win.
void merge_profile_into(json& section, const std::string& json_path, const std::string& file,
                        const fs::path& scene_dir) {
  if (!section.is_object()) return;
  const auto profile = section.find("profile");
  if (profile == section.end() || profile->is_null()) return;  // null: --set device.profile=null
  const Where where{file, json_path + ".profile"};
  if (!profile->is_string())
    fail(where, "expected the name of a device profile or a path to one (a string), found " + found(*profile));
  const std::string name = profile->get<std::string>();
  if (name.empty()) fail(where, "expected the name of a device profile, found \"\"");
  std::string message;
  const auto path = locate_profile(name, scene_dir, message);
  if (!path) fail(where, message);
  const std::string display = path->string();
  json merged = read_json(*path, display, "device profile");
  if (!merged.is_object())
    throw SceneError(display + ": expected a JSON object of device keys, found " + found(merged));
  for (const char* key : {"plugin", "profile"})
    if (merged.contains(key))
      throw SceneError(display + ": " + key +
                       ": not allowed in a device profile (the scene's device section chooses "
                       "the plugin and the profile)");
  for (const auto& [key, value] : section.items()) merged[key] = value;
  section = std::move(merged);
}

// The scene's device section, or each of its "devices".
}  // namespace

void merge_profiles(json& document, const std::string& file, const fs::path& scene_dir) {
  if (const auto device = document.find("device"); device != document.end())
    merge_profile_into(*device, "device", file, scene_dir);
  const auto devices = document.find("devices");
  if (devices == document.end() || !devices->is_array()) return;
  for (std::size_t i = 0; i < devices->size(); ++i) {
    json& entry = (*devices)[i];
    if (!entry.is_object()) continue;
    if (const auto device = entry.find("device"); device != entry.end())
      merge_profile_into(*device, "devices." + std::to_string(i) + ".device", file, scene_dir);
  }
}


}  // namespace haptic::scene_files

namespace haptic {

std::filesystem::path find_device_profile(const std::string& name, const std::filesystem::path& scene_dir) {
  std::string message;
  const auto path = scene_files::locate_profile(name, scene_dir, message);
  if (!path) throw SceneError(message);
  return *path;
}

}  // namespace haptic
