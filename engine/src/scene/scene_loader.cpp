// A scene file to a haptic::Scene: read the document (document.cpp), apply
// the --set overrides around the profile merge (overrides.cpp,
// profiles.cpp), check the top level and each device against key tables,
// and the objects against theirs (objects.cpp).
#include <algorithm>
#include <array>
#include <cctype>

#include "../schema/hints.hpp"
#include "document.hpp"
#include "haptic/config.hpp"
#include "haptic/errors.hpp"
#include "haptic/scene.hpp"
#include "objects.hpp"
#include "overrides.hpp"
#include "profiles.hpp"

namespace haptic {
namespace fs = std::filesystem;
using nlohmann::json;
using schema::fail;
using schema::found;
using schema::Where;

namespace {

constexpr double kAny = 1e300;

constexpr std::array kSceneKeys{
    ConfigKey{"name", ConfigType::string, "", "auto", "a name (auto = the file's stem)"},
    ConfigKey{"description", ConfigType::string, "", "\"\"", "one line for people"},
    ConfigKey{"duration", ConfigType::quantity, "s", "10 s", "how long a run lasts", 0.0, kAny, "", true},
    ConfigKey{"seed", ConfigType::integer, "", "1", "the seed of every random draw (operators, populations)", 0.0},
    ConfigKey{"plugin_paths", ConfigType::json, "", "[]", "extra plugin directories, relative to the scene"},
    ConfigKey{"device", ConfigType::json, "", "null", "the device: {\"plugin\": \"simulated\", ...}"},
    ConfigKey{"devices", ConfigType::json, "", "null", "several devices: [{\"name\": ..., \"device\": ...}]"},
    ConfigKey{"collision", ConfigType::json, "", "null", "the collision backend: {\"plugin\": \"bullet\"}"},
    ConfigKey{"stabilizer", ConfigType::json, "", "null", "the stabilizer: {\"plugin\": \"none\", ...}"},
    ConfigKey{"objects", ConfigType::json, "", "[]", "the scene's objects"},
    ConfigKey{"operator", ConfigType::json, "", "null", "the simulated operator (docs/operators.md)"},
};

constexpr std::array kDeviceEntryKeys{
    ConfigKey{"name", ConfigType::string, "", "", "a name for the device, e.g. \"left\""},
    ConfigKey{"device", ConfigType::json, "", "null", "the device: {\"plugin\": \"simulated\", ...}"},
    ConfigKey{"stabilizer", ConfigType::json, "", "null", "its own stabilizer (default: the scene's)"},
    ConfigKey{"operator", ConfigType::json, "", "null", "its own operator (default: the scene's)"},
    ConfigKey{"seed", ConfigType::integer, "", "auto", "its own seed (auto = the scene's seed + its index)", 0.0},
};

Config check(const json& value, std::span<const ConfigKey> keys, const Where& where, const std::string& what) {
  return validate_config(value, keys.data(), keys.size(), where.str(), what);
}

// A plugin section (`value`, null when absent) at `where`; `kind` is
// "device", "collision" or "stabilizer".
PluginSection plugin_section(const json& value, const Where& where, const char* kind, const char* example) {
  if (value.is_null()) fail(where, std::string("required section is missing (an object such as ") + example + ")");
  if (!value.is_object()) fail(where, std::string("expected an object such as ") + example + ", found " + found(value));
  const auto plugin = value.find("plugin");
  if (plugin == value.end() || plugin->is_null())
    fail(where / "plugin", std::string("required key is missing (the name of the ") + kind +
                               " plugin; `haptic plugins` lists them)");
  if (!plugin->is_string()) fail(where / "plugin", "expected a plugin name (a string), found " + found(*plugin));
  PluginSection section;
  section.plugin = plugin->get<std::string>();
  if (section.plugin.empty()) fail(where / "plugin", "expected a plugin name, found \"\"");
  section.where = where.str();
  for (const auto& [name, v] : value.items())
    if (name != "plugin" && name != "profile" && !schema::is_documentation_key(name)) section.config[name] = v;
  return section;
}

json operator_section(const json& value, const Where& where) {
  if (!value.is_object() && !value.is_null())
    fail(where, "expected an object such as {\"type\": \"hand\"}, found " + found(value));
  return value;
}

// "devices": [{"name": "left", "device": {...}, "stabilizer": {...}, "operator": {...}, "seed": 2}, ...]:
// stabilizer, operator and seed default to the scene's (the seed plus the index).
std::vector<SceneDevice> scene_devices(const json& list, const Scene& scene, const Config& top,
                                       const Where& where) {
  if (!list.is_array() || list.empty())
    fail(where, "expected a non-empty array of devices such as [{\"name\": \"left\", \"device\": "
                "{\"plugin\": \"simulated\"}}], found " + found(list));
  std::vector<SceneDevice> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& entry = list[i];
    const Where at = where / i;
    if (!entry.is_object())
      fail(at, "expected an object such as {\"name\": \"left\", \"device\": {\"plugin\": \"simulated\"}}, found " +
                   found(entry));
    const Config c = check(entry, kDeviceEntryKeys, at, "a device of the scene");
    SceneDevice d;
    d.name = c.string("name");
    const bool word = !d.name.empty() && std::all_of(d.name.begin(), d.name.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
    });
    if (!word)
      fail(at / "name", "expected a name of letters, digits, '_' or '-' (it prefixes the device's log "
                        "columns), found " + found(entry["name"]));
    for (const auto& other : out)
      if (other.name == d.name) fail(at / "name", "duplicate device name \"" + d.name + "\"");
    d.device = plugin_section(c.raw_or_null("device"), at / "device", "device", "{\"plugin\": \"simulated\"}");
    const json& stabilizer = c.raw_or_null("stabilizer");
    d.stabilizer = stabilizer.is_null() && !top.raw_or_null("stabilizer").is_null()
                       ? plugin_section(top.raw_or_null("stabilizer"), Where{at.file, "stabilizer"}, "stabilizer",
                                        "{\"plugin\": \"none\"}")
                       : plugin_section(stabilizer, at / "stabilizer", "stabilizer",
                                        "{\"plugin\": \"none\"}, or one for the whole scene");
    const json& own_operator = c.raw_or_null("operator");
    d.operator_spec = own_operator.is_null() ? top.raw_or_null("operator") : operator_section(own_operator, at / "operator");
    d.operator_where = own_operator.is_null() ? Where{at.file, "operator"}.str() : (at / "operator").str();
    d.seed = c.has("seed") ? c.raw("seed").get<std::uint64_t>() : scene.seed + i;
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace

std::optional<ConfigKey> scene_files::top_level_key(std::string_view path) { return find_key(kSceneKeys, path); }
std::optional<ConfigKey> scene_files::device_entry_key(std::string_view path) {
  return find_key(kDeviceEntryKeys, path);
}

Scene parse_scene(json document, const fs::path& file, std::span<const std::string> overrides) {
  const std::string name = file.string();
  const Where top{name, ""};
  if (!document.is_object()) throw SceneError(name + ": expected a JSON object (a scene), found " + found(document));
  Scene scene;
  scene.file = fs::absolute(file).lexically_normal();
  scene.source = name;
  const fs::path dir = scene.directory();

  // A changed profile must be known before the merge; every other override
  // applies to the merged document so that it beats the profile.
  for (const auto& o : overrides)
    if (scene_files::is_profile_override(o)) apply_override(document, o, name);
  scene_files::merge_profiles(document, name, dir);
  for (const auto& o : overrides)
    if (!scene_files::is_profile_override(o)) apply_override(document, o, name);
  if (!document.is_object()) throw SceneError(name + ": expected a JSON object (a scene), found " + found(document));

  const Config c = validate_config(document, kSceneKeys.data(), kSceneKeys.size(), name, "a scene (top level)");
  scene.name = c.has("name") ? c.string("name") : file.stem().string();
  scene.description = c.string("description");
  scene.duration_s = c.number("duration");
  scene.seed = c.raw("seed").get<std::uint64_t>();
  const json& paths = c.raw("plugin_paths");
  if (!paths.is_array()) fail(top / "plugin_paths", "expected an array of directories, found " + found(paths));
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (!paths[i].is_string())
      fail(top / "plugin_paths" / i, "expected a directory (a string), found " + found(paths[i]));
    const fs::path p = paths[i].get<std::string>();
    scene.plugin_paths.push_back((p.is_absolute() ? p : dir / p).lexically_normal());
  }

  const bool several = !c.raw_or_null("devices").is_null();
  if (several && !c.raw_or_null("device").is_null())
    fail(top / "devices", "a scene has either one \"device\" or a list of \"devices\", not both");
  SceneDevice single;
  if (!several)
    single.device = plugin_section(c.raw_or_null("device"), top / "device", "device", "{\"plugin\": \"simulated\"}");
  scene.collision = plugin_section(c.raw_or_null("collision"), top / "collision", "collision", "{\"plugin\": \"bullet\"}");
  if (!several)
    single.stabilizer =
        plugin_section(c.raw_or_null("stabilizer"), top / "stabilizer", "stabilizer", "{\"plugin\": \"none\"}");

  const json& objects = c.raw("objects");
  if (!objects.is_array()) fail(top / "objects", "expected an array of objects, found " + found(objects));
  for (std::size_t i = 0; i < objects.size(); ++i) {
    SceneObject object = scene_files::scene_object(objects[i], i, top / "objects" / i, dir);
    for (std::size_t j = 0; j < scene.objects.size(); ++j)
      if (scene.objects[j].name == object.name)
        fail(top / "objects" / i / "name",
             "duplicate object name \"" + object.name + "\" (also objects." + std::to_string(j) + ")");
    scene.objects.push_back(std::move(object));
  }

  const json& scene_operator = operator_section(c.raw_or_null("operator"), top / "operator");
  if (several) {
    scene.devices = scene_devices(c.raw("devices"), scene, c, top / "devices");
  } else {
    single.operator_spec = scene_operator;
    single.operator_where = (top / "operator").str();
    single.seed = scene.seed;
    scene.devices.push_back(std::move(single));
  }
  scene.resolved = std::move(document);
  return scene;
}

Scene Scene::for_device(std::size_t index) const {
  if (index >= devices.size())
    throw SceneError(file.string() + ": devices: no device " + std::to_string(index) + " (the scene has " +
                     std::to_string(device_count()) + ")");
  if (devices.size() == 1) return *this;
  Scene one = *this;
  one.devices = {devices[index]};
  one.seed = devices[index].seed;
  return one;
}

Scene with_operator_sample(const Scene& scene, int sample) {
  Scene s = scene;
  for (auto& d : s.devices) d.population = {d.seed, sample};
  return s;
}

Scene load_scene(const fs::path& file, std::span<const std::string> overrides) {
  return parse_scene(scene_files::read_json(file, file.string(), "scene file"), file, overrides);
}

}  // namespace haptic
