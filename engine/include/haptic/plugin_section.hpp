#pragma once
// One configured plugin instance as a scene declares it (MuJoCo's split of a
// stateless plugin type from named, configured instances):
// {"plugin": "sfa", "kv": "0.8 N/mm", ...}.
#include <string>

#include <nlohmann/json.hpp>

namespace haptic {

struct PluginSection {
  std::string plugin;
  nlohmann::json config = nlohmann::json::object();  // the section without "plugin"/"profile"
  std::string where;  // "scenes/a.json: stabilizer", for messages
};

}  // namespace haptic
