#pragma once
// Values a scene may hold that are valid but probably not what was meant:
// in a scene file a bare number is SI, so "stiffness": 0.8 is 0.8 N/m and
// "size": [10, 100, 100] is a box of 10 m. `haptic validate` and `haptic
// run` print these before anything runs, each with the figure and why:
// a stiffness below 10 N/m or above 100 N/mm, a k_v far from k_p, an object
// larger than the device's workspace in every direction, a simulated handle
// that starts inside an object, an operator script longer than the scene.
#include <string>
#include <vector>

#include <boost/config.hpp>

#include "haptic/registry.hpp"
#include "haptic/rig.hpp"
#include "haptic/scene.hpp"

namespace haptic {

// One message per finding, each starting with the file and the JSON path.
BOOST_SYMBOL_VISIBLE std::vector<std::string> plausibility_warnings(const Scene& scene, Rig& rig,
                                                                    PluginRegistry& registry);

}  // namespace haptic
