#pragma once
// The plugin registry: finds plugin libraries on a search path, loads them
// through Boost.DLL, checks their descriptors, and builds configured
// instances. Libraries stay loaded for the life of the process, so no object
// a plugin made can outlive its code.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <boost/config.hpp>

#include "haptic/plugin.hpp"
#include "haptic/plugin_section.hpp"

namespace haptic {

struct PluginInfo {
  PluginKind kind;
  std::string name;
  std::string version;
  std::string description;
  std::filesystem::path path;  // empty for statically registered plugins
  const PluginDescriptor* descriptor = nullptr;
};

struct RefusedPlugin {
  std::filesystem::path path;
  std::string reason;
};

class BOOST_SYMBOL_VISIBLE PluginRegistry {
 public:
  // Starts with default_search_path().
  PluginRegistry();
  // Searches exactly these directories (tests, sandboxed applications).
  explicit PluginRegistry(std::vector<std::filesystem::path> search_path);
  ~PluginRegistry();

  // $HAPTIC_PLUGIN_PATH (colon-separated), then haptic/plugins beside the
  // core library (build tree and install prefix alike).
  static std::vector<std::filesystem::path> default_search_path();

  void add_search_dir(const std::filesystem::path& dir);
  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

  // Registers a plugin linked into the application. Registering the same
  // descriptor twice is a no-op; another plugin of the same kind and name is
  // an error (PluginError).
  void register_static(DescriptorFunction* function);

  // Loads one library file. Throws PluginError naming the file and the reason
  // (no descriptor, other ABI version, duplicate name, not a library).
  const PluginInfo& load_file(const std::filesystem::path& file);

  // Loads every plugin file on the search path not yet loaded; files that
  // are refused are listed in refused() (and never abort the scan).
  void scan();

  // The plugin of that kind and name (scanning first if needed). An unknown
  // name throws PluginError listing the plugins of that kind that were found.
  const PluginInfo& get(PluginKind kind, const std::string& name);

  std::vector<PluginInfo> plugins() const;
  const std::vector<RefusedPlugin>& refused() const { return refused_; }

  // Validates a scene section against the plugin's keys.
  Config configure(PluginKind kind, const PluginSection& section);

  std::unique_ptr<Device> create_device(const PluginSection& section, PluginContext context);
  std::unique_ptr<CollisionBackend> create_collision(const PluginSection& section,
                                                     PluginContext context);
  std::unique_ptr<Stabilizer> create_stabilizer(const PluginSection& section,
                                                PluginContext context);

 private:
  const PluginInfo& add(const PluginDescriptor* descriptor, const std::filesystem::path& path);

  std::vector<std::filesystem::path> search_path_;
  std::vector<PluginInfo> plugins_;
  std::vector<RefusedPlugin> refused_;
  std::vector<std::filesystem::path> scanned_files_;
  bool scanned_ = false;
};

}  // namespace haptic
