#pragma once
// The `phantom` plugin's descriptor, for applications (and tests) that link
// the static library and call PluginRegistry::register_static().
#include "haptic/plugin.hpp"

namespace haptic::plugins::phantom {
const haptic::PluginDescriptor* descriptor();
}
