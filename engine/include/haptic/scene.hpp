#pragma once
// The scene model: a JSON file parsed, merged with its device profile,
// overridden by --set, validated, and resolved to SI. See docs/scenes.md.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <boost/config.hpp>
#include <nlohmann/json.hpp>

#include "haptic/plugin_section.hpp"
#include "haptic/scene_object.hpp"
#include "haptic/simulation.hpp"

namespace haptic {

// One device of the scene with what drives it. A scene with one "device"
// has one, with an empty name; a scene with a "devices" list (docs/scenes.md)
// has one per entry, each with its own collision proxy, stabilizer instance
// and safety layer, all ticked in one servo loop (haptic/rig.hpp).
struct SceneDevice {
  std::string name;              // "" for the one device of a scene with "device"
  PluginSection device;          // profile already merged in
  PluginSection stabilizer;      // its own, or the scene's
  nlohmann::json operator_spec;  // its own "operator", or the scene's (or null)
  std::string operator_where;    // file + JSON path of operator_spec, for messages
  std::uint64_t seed = 1;        // its own, or the scene's seed + its index
  // sample > 0: the simulated operator is that hand of the population drawn
  // from population.seed instead (docs/operators.md, "Populations"; the
  // benchmark's --operators, `--operator-sample K`). with_operator_sample() sets it.
  PopulationRequest population;
};

struct Scene {
  std::filesystem::path file;  // absolute path of the scene file
  std::string source;          // the file as it was given, for messages
  std::string name;
  std::string description;
  double duration_s = 10.0;
  std::uint64_t seed = 1;
  std::vector<std::filesystem::path> plugin_paths;  // extra plugin directories, absolute
  PluginSection collision;
  std::vector<SceneObject> objects;
  std::vector<SceneDevice> devices;  // never empty
  nlohmann::json resolved;           // the whole document after profile merge and overrides

  std::filesystem::path directory() const { return file.parent_path(); }
  std::size_t device_count() const { return devices.size(); }
  // The scene of device `index` alone: the same objects, collision and
  // duration with that device (named as in the scene) and its seed as the
  // scene's. Throws SceneError past the last device.
  BOOST_SYMBOL_VISIBLE Scene for_device(std::size_t index) const;
};

// Reads, merges, overrides ("PATH=VALUE", dotted path into the resolved
// scene) and validates a scene. Throws SceneError whose message names the
// file, the line or JSON path, what was expected and what was found.
BOOST_SYMBOL_VISIBLE Scene load_scene(const std::filesystem::path& file,
                                      std::span<const std::string> overrides = {});

// The same from an already parsed document; `file` is used for messages and
// relative paths.
BOOST_SYMBOL_VISIBLE Scene parse_scene(nlohmann::json document, const std::filesystem::path& file,
                                       std::span<const std::string> overrides = {});

// Applies one "PATH=VALUE" override to a JSON document. VALUE is JSON when it
// parses as JSON, else a string ("0.8 N/mm"). Throws SceneError.
BOOST_SYMBOL_VISIBLE void apply_override(nlohmann::json& document, const std::string& assignment,
                                         const std::string& file_for_messages);

// The scene with every device's operator replaced by hand `sample` of the
// population drawn from that device's seed (sample 0: the scene as it is).
BOOST_SYMBOL_VISIBLE Scene with_operator_sample(const Scene& scene, int sample);

// A JSON data file read as scenes are: comments allowed, a duplicate key
// refused with its JSON path, errors with the file's line and column; `what`
// says what it is ("collision cases"). Throws SceneError.
BOOST_SYMBOL_VISIBLE nlohmann::json read_json_document(const std::filesystem::path& file, const char* what);

// Where a device profile named in a scene is found: a path (relative to the
// scene) when it contains '/' or ends in .json; otherwise NAME.json in
// $HAPTIC_DEVICE_PATH, in a devices/ folder beside the scene or above it, in
// the installed share/haptic/devices and in the source tree's devices/.
BOOST_SYMBOL_VISIBLE std::filesystem::path find_device_profile(const std::string& name,
                                                               const std::filesystem::path& scene_dir);

}  // namespace haptic
