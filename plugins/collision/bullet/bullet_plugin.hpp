#pragma once
// Entry points of the `bullet` collision plugin (also used by tests and the
// collision benchmark, which link the static library).
#include <memory>
#include <span>
#include <string>

#include "haptic/config.hpp"
#include "haptic/plugin.hpp"
#include "haptic/scene_object.hpp"

namespace haptic::plugins::bullet {

class GodObjectBackend;

const haptic::PluginDescriptor* descriptor();

// Builds the backend for `objects` with a validated configuration. Throws
// SceneError naming `where` and the object.
std::unique_ptr<GodObjectBackend> make_backend(std::span<const SceneObject> objects,
                                               const Config& config, const std::string& where);

}  // namespace haptic::plugins::bullet
