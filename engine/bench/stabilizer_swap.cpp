#include "haptic/bench/stabilizer_swap.hpp"

namespace haptic::bench {

std::vector<std::string> replace_stabilizer(Scene& scene, const std::string& name, PluginRegistry& registry) {
  std::vector<std::string> dropped;
  if (name.empty() || name == scene.stabilizer.plugin) return dropped;
  const PluginInfo& info = registry.get(PluginKind::stabilizer, name);
  nlohmann::json kept = nlohmann::json::object();
  for (const auto& [key, value] : scene.stabilizer.config.items()) {
    bool known = false;
    for (std::size_t i = 0; i < info.descriptor->key_count; ++i)
      known = known || key == info.descriptor->keys[i].name;
    if (known) kept[key] = value;
    else dropped.push_back(key);
  }
  scene.stabilizer.plugin = name;
  scene.stabilizer.config = kept;
  return dropped;
}

}  // namespace haptic::bench
