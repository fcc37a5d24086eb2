#pragma once
// What a plugin library exports: one descriptor, reached through the
// Boost.DLL alias `haptic_plugin_descriptor`. The registry reads
// `abi_version` (always the first member) before it touches anything else
// and refuses a library built against another version of these headers.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include <boost/config.hpp>
#include <nlohmann/json.hpp>

#include "haptic/collision.hpp"
#include "haptic/config.hpp"
#include "haptic/device.hpp"
#include "haptic/scene_object.hpp"
#include "haptic/stabilizer.hpp"

namespace haptic {

// Bump whenever any interface header changes layout or virtual functions.
// 2: DeviceInfo has a workspace; 3: Device::input_ended(); 4: simulation,
// recorded input and own scheduler became optional device capabilities, the
// operator reaches a simulated device through its Simulation, ConfigKey has
// min_exclusive; 5: PluginContext::derived, Simulation::operator_key and
// initial_position, OperatorSegment's plan (summary, duration).
inline constexpr std::uint32_t kPluginAbiVersion = 5;

enum class PluginKind : std::uint32_t { device = 1, collision = 2, stabilizer = 3 };

BOOST_SYMBOL_VISIBLE const char* to_string(PluginKind kind);

// Everything a factory may use to build an instance.
struct PluginContext {
  const Config* config = nullptr;          // validated, SI
  std::filesystem::path scene_dir;         // relative files (meshes, libraries) resolve here
  std::uint64_t seed = 1;                  // for randomized models (operator noise)
  const DeviceInfo* device = nullptr;      // collision + stabilizer: the device they serve
  std::span<const SceneObject> objects;    // collision: the scene's objects
  // When set (`haptic validate`), the factory writes here, by key name, the
  // value it derived for each key left "auto" (SI number, or JSON), so that
  // what will run can be shown before it runs. Null otherwise.
  nlohmann::json* derived = nullptr;
};

struct PluginDescriptor {
  std::uint32_t abi_version;  // must stay first: read before anything else
  PluginKind kind;
  const char* name;
  const char* version;
  const char* description;  // one line
  const ConfigKey* keys;
  std::size_t key_count;
  // Exactly the one matching `kind` is set. May throw (SceneError, DeviceError).
  std::unique_ptr<Device> (*create_device)(const PluginContext&);
  std::unique_ptr<CollisionBackend> (*create_collision)(const PluginContext&);
  std::unique_ptr<Stabilizer> (*create_stabilizer)(const PluginContext&);
};

using DescriptorFunction = const PluginDescriptor*();

}  // namespace haptic

// In a plugin's source: HAPTIC_EXPORT_PLUGIN(function) where `function`
// returns `const haptic::PluginDescriptor*`. Plugins of this tree are built
// by haptic_add_plugin (cmake/HapticPlugin.cmake), which compiles them with
// HAPTIC_STATIC_PLUGIN (so the macro exports nothing) and generates the
// export for the loadable file itself; the macro is for plugins built
// another way. A statically linked plugin exports nothing: the application
// passes the function to PluginRegistry::register_static().
#ifdef HAPTIC_STATIC_PLUGIN
#define HAPTIC_EXPORT_PLUGIN(function)
#else
#include <boost/dll/alias.hpp>
#define HAPTIC_EXPORT_PLUGIN(function) BOOST_DLL_ALIAS(function, haptic_plugin_descriptor)
#endif
