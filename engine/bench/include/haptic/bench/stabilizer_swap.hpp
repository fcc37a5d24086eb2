#pragma once
// Putting another stabilizer plugin into a scene: keys of the scene's
// stabilizer section that the new plugin does not declare are dropped, the
// rest are kept (shared by `haptic run --stabilizer` and `haptic bench`).
#include <string>
#include <vector>

#include "haptic/registry.hpp"
#include "haptic/scene.hpp"

namespace haptic::bench {

// Returns the names of the dropped keys (empty when none, or when `name` is
// empty or already the scene's plugin). Throws PluginError for an unknown name.
std::vector<std::string> replace_stabilizer(Scene& scene, const std::string& name, PluginRegistry& registry);

}  // namespace haptic::bench
