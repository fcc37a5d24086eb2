#pragma once
// From a scene to running parts: every plugin instance the scene names,
// built through the registry, put together as engines in a rig. Off the
// servo thread (building allocates and may throw SceneError, PluginError or
// DeviceError, each naming the file and the key).
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <boost/config.hpp>

#include "haptic/engine.hpp"
#include "haptic/registry.hpp"
#include "haptic/rig.hpp"
#include "haptic/scene.hpp"
#include "haptic/simulation.hpp"

namespace haptic {

// Device `index` of the scene as build_engine makes it, on its own (a
// stand-in's simulated tip, a tool that drives a device without an engine).
BOOST_SYMBOL_VISIBLE std::unique_ptr<Device> build_device(const Scene& scene, PluginRegistry& registry,
                                                          std::size_t index = 0);
// The engine of device `index` of the scene: its device (a simulated one
// with the scene's operator, or the population hand the scene asks for),
// the collision backend over the scene's objects, and its stabilizer.
BOOST_SYMBOL_VISIBLE std::unique_ptr<Engine> build_engine(const Scene& scene, PluginRegistry& registry,
                                                          std::size_t index = 0);
// One engine per device of the scene, in its order.
BOOST_SYMBOL_VISIBLE std::unique_ptr<Rig> build_rig(const Scene& scene, PluginRegistry& registry);
// A stabilizer from a scene section for a device (for swaps; off the servo thread).
BOOST_SYMBOL_VISIBLE std::unique_ptr<Stabilizer> build_stabilizer(const Scene& scene, const PluginSection& section,
                                                                  PluginRegistry& registry, const DeviceInfo& device);

// Puts stabilizer plugin `name` into every device of the scene: keys of a
// device's stabilizer section that the new plugin does not declare are
// dropped, the rest kept. Returns the dropped keys (each once). "" or the
// plugin already there changes nothing.
BOOST_SYMBOL_VISIBLE std::vector<std::string> replace_stabilizer(Scene& scene, const std::string& name,
                                                                 PluginRegistry& registry);

}  // namespace haptic
