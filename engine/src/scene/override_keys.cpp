#include "haptic/override_keys.hpp"

#include <cstdlib>

#include "haptic/device_profile.hpp"
#include "haptic/errors.hpp"
#include "haptic/simulation.hpp"
#include "haptic/units.hpp"
#include "objects.hpp"
#include "overrides.hpp"

namespace haptic {
namespace {

using nlohmann::json;

std::optional<ConfigKey> plugin_key(PluginKind kind, const std::string& plugin, std::string_view path,
                                    PluginRegistry& registry) {
  const PluginInfo* info = nullptr;
  try {
    info = &registry.get(kind, plugin);
  } catch (const PluginError&) {
    return std::nullopt;  // building the scene says what is wrong with the name
  }
  const std::span<const ConfigKey> own(info->descriptor->keys, info->descriptor->key_count);
  if (kind != PluginKind::device) return find_key(own, path);
  return find_key(device_keys(own), path);
}

// The operator's keys belong to the simulated device: ask a device built for the purpose.
std::optional<ConfigKey> operator_key(const Scene& scene, std::size_t index, std::string_view path,
                                      PluginRegistry& registry) {
  const SceneDevice& d = scene.devices[index];
  PluginContext context;
  context.scene_dir = scene.directory();
  context.seed = d.seed;
  context.objects = scene.objects;
  try {
    const auto device = registry.create_device(d.device, context);
    Simulation* simulation = device->simulation();
    if (simulation == nullptr) return std::nullopt;
    simulation->set_operator(d.operator_spec, d.operator_where, d.population);
    return simulation->operator_key(path);
  } catch (const Error&) {
    return std::nullopt;  // building the scene reports it
  }
}

// "a.b.c" -> {"a", "b.c"}.
std::pair<std::string_view, std::string_view> head(std::string_view path) {
  const std::size_t dot = path.find('.');
  if (dot == std::string_view::npos) return {path, {}};
  return {path.substr(0, dot), path.substr(dot + 1)};
}

std::optional<std::size_t> index_of(std::string_view part, std::size_t size) {
  if (part.empty() || part.find_first_not_of("0123456789") != std::string_view::npos || part.size() > 9)
    return std::nullopt;
  const std::size_t i = std::strtoul(std::string(part).c_str(), nullptr, 10);
  return i < size ? std::optional<std::size_t>(i) : std::nullopt;
}

// A device's own sections: "device.K", "stabilizer.K", "operator.K".
std::optional<ConfigKey> device_section_key(const Scene& scene, std::size_t index, std::string_view path,
                                            PluginRegistry& registry) {
  const auto [section, rest] = head(path);
  if (rest.empty()) return std::nullopt;
  const SceneDevice& d = scene.devices[index];
  if (section == "device") return plugin_key(PluginKind::device, d.device.plugin, rest, registry);
  if (section == "stabilizer") return plugin_key(PluginKind::stabilizer, d.stabilizer.plugin, rest, registry);
  if (section == "operator") return operator_key(scene, index, rest, registry);
  return std::nullopt;
}

// "0.8" -> true when it is a bare number other than 0 for that key.
bool bare(const json& value, const ConfigKey& key) {
  if (value.is_array()) {
    for (const auto& v : value)
      if (needs_unit(v, key.unit)) return true;
    return false;
  }
  return needs_unit(value, key.unit);
}

// "5 mm" -> true; 5, "5", "0" -> false.
bool has_unit(const json& value) {
  if (!value.is_string()) return false;
  try {
    return parse_quantity(value.get<std::string>()).dimension != Dimension{};
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::optional<ConfigKey> override_key(const Scene& scene, const std::string& path, PluginRegistry& registry) {
  const auto [first, rest] = head(path);
  if (first == "devices") {  // a list of one device too
    const auto [number, below] = head(rest);
    const auto index = index_of(number, scene.device_count());
    if (!index) return std::nullopt;
    if (const auto key = scene_files::device_entry_key(below)) return key;
    return device_section_key(scene, *index, below, registry);
  }
  if (first == "objects") {
    const auto [number, below] = head(rest);
    const auto index = index_of(number, scene.objects.size());
    if (!index) return std::nullopt;
    return scene_files::object_key(scene.objects[*index].shape, below);
  }
  if (first == "collision" && !rest.empty()) return plugin_key(PluginKind::collision, scene.collision.plugin, rest, registry);
  if (first == "device" || first == "stabilizer" || first == "operator") return device_section_key(scene, 0, path, registry);
  return scene_files::top_level_key(path);
}

void check_override_units(const Scene& scene, std::span<const std::string> overrides, PluginRegistry& registry) {
  for (const auto& assignment : overrides) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos) continue;  // the loader has refused it already
    const std::string path = assignment.substr(0, eq), text = assignment.substr(eq + 1);
    json value;
    try {
      value = json::parse(text);
    } catch (const json::exception&) {
      value = text;
    }
    const auto key = override_key(scene, path, registry);
    if (!key || (key->type != ConfigType::quantity && key->type != ConfigType::vector3) || !bare(value, *key))
      continue;
    const std::string where = scene.source + ": --set " + assignment;
    if (!value.is_array())
      throw SceneError(needs_unit_message(where, value.is_string() ? value.get<std::string>() : text, key->unit,
                                          "--set " + path + "="));
    // A vector: each element with its unit, e.g. ["0 mm", "5 mm", "0 mm"].
    std::string example = "--set '" + path + "=[";
    // (an element written with its unit keeps it as written)
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string written = value[i].is_string() ? value[i].get<std::string>() : value[i].dump();
      example += (i ? ", \"" : "\"") + written + (has_unit(value[i]) ? "" : " " + display_unit(key->unit).symbol) +
                 "\"";
    }
    const std::string kind = describe_dimension(parse_dimension(key->unit));
    throw SceneError(where + ": each " + kind.substr(0, kind.find(" (")) +
                     " needs its unit on the command line (bare, the numbers would be " + key->unit + "), e.g. " +
                     example + "]'");
  }
}

}  // namespace haptic
