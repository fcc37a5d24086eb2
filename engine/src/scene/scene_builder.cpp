#include "haptic/scene_builder.hpp"

#include <algorithm>

#include "haptic/errors.hpp"
#include "haptic/simulation.hpp"

namespace haptic {
namespace {

PluginContext context_of(const Scene& scene, std::uint64_t seed) {
  PluginContext context;
  context.scene_dir = scene.directory();
  context.seed = seed;
  context.objects = scene.objects;
  return context;
}

}  // namespace

std::unique_ptr<Stabilizer> build_stabilizer(const Scene& scene, const PluginSection& section,
                                             PluginRegistry& registry, const DeviceInfo& device) {
  PluginContext context = context_of(scene, scene.seed);
  context.device = &device;
  return registry.create_stabilizer(section, context);
}

std::unique_ptr<Device> build_device(const Scene& scene, PluginRegistry& registry, std::size_t index) {
  if (index >= scene.devices.size())
    throw SceneError(scene.file.string() + ": devices: no device " + std::to_string(index) + " (the scene has " +
                     std::to_string(scene.devices.size()) + ")");
  for (const auto& dir : scene.plugin_paths) registry.add_search_dir(dir);
  const SceneDevice& d = scene.devices[index];
  auto device = registry.create_device(d.device, context_of(scene, d.seed));
  // A simulated device gets the scene's operator through its simulation;
  // on real hardware the operator is the person holding it.
  if (Simulation* simulation = device->simulation()) {
    simulation->set_operator(d.operator_spec, d.operator_where, d.population);
  } else if (d.population.sample > 0) {
    throw SceneError(d.device.where + ": operator population sample " + std::to_string(d.population.sample) +
                     ": device plugin \"" + d.device.plugin + "\" is not simulated; a population sample "
                     "replaces a simulated hand");
  }
  return device;
}

std::unique_ptr<Engine> build_engine(const Scene& scene, PluginRegistry& registry, std::size_t index) {
  auto device = build_device(scene, registry, index);
  const SceneDevice& d = scene.devices[index];
  const DeviceInfo info = device->info();

  PluginContext collision_context = context_of(scene, d.seed);
  collision_context.device = &info;
  auto collision = registry.create_collision(scene.collision, collision_context);
  PluginContext stabilizer_context = context_of(scene, d.seed);
  stabilizer_context.device = &info;
  auto stabilizer = registry.create_stabilizer(d.stabilizer, stabilizer_context);

  EngineOptions engine_options;
  engine_options.max_contacts = std::max<std::size_t>(collision->capacity(), 1);
  return std::make_unique<Engine>(std::move(device), std::move(collision), std::move(stabilizer), engine_options);
}

std::unique_ptr<Rig> build_rig(const Scene& scene, PluginRegistry& registry) {
  std::vector<std::string> names;
  std::vector<std::unique_ptr<Engine>> engines;
  for (std::size_t i = 0; i < scene.devices.size(); ++i) {
    names.push_back(scene.devices[i].name);
    engines.push_back(build_engine(scene, registry, i));
  }
  return std::make_unique<Rig>(std::move(names), std::move(engines));
}

std::vector<std::string> replace_stabilizer(Scene& scene, const std::string& name, PluginRegistry& registry) {
  std::vector<std::string> dropped;
  if (name.empty()) return dropped;
  for (auto& d : scene.devices) {
    if (name == d.stabilizer.plugin) continue;
    const PluginInfo& info = registry.get(PluginKind::stabilizer, name);
    nlohmann::json kept = nlohmann::json::object();
    for (const auto& [key, value] : d.stabilizer.config.items()) {
      bool known = false;
      for (std::size_t i = 0; i < info.descriptor->key_count; ++i) known = known || key == info.descriptor->keys[i].name;
      if (known) kept[key] = value;
      else if (std::find(dropped.begin(), dropped.end(), key) == dropped.end()) dropped.push_back(key);
    }
    d.stabilizer.plugin = name;
    d.stabilizer.config = kept;
  }
  return dropped;
}

}  // namespace haptic
