#pragma once
// What a --set PATH=VALUE writes to: the key a path names in a loaded scene
// (a plugin's, through the registry; an object's, its material's or its
// rotation's; the scene's own; the simulated operator's, through the
// device's Simulation), and the command line's rule that a dimensional
// value carries its unit.
#include <optional>
#include <span>
#include <string>

#include <boost/config.hpp>

#include "haptic/config.hpp"
#include "haptic/registry.hpp"
#include "haptic/scene.hpp"

namespace haptic {

// The key `path` names ("stabilizer.kv", "objects.0.size.1", "duration",
// "operator.script.2.depth"), or none (a list index, a documentation key,
// a plugin that cannot be loaded here).
BOOST_SYMBOL_VISIBLE std::optional<ConfigKey> override_key(const Scene& scene, const std::string& path,
                                                           PluginRegistry& registry);

// Refuses a --set that writes a bare number other than 0 ("0.8", or
// [0, 0.1, 0] for a vector) to a key of a dimensional unit: bare, it would
// silently be SI (0.8 N/m). The message names the scene file, the override,
// the quantity and an example with a unit. Throws SceneError.
BOOST_SYMBOL_VISIBLE void check_override_units(const Scene& scene, std::span<const std::string> overrides,
                                               PluginRegistry& registry);

}  // namespace haptic
