#include "test_paths.hpp"

namespace haptic::test {

PluginRegistry& registry() {
  static PluginRegistry* instance = [] {
    // Lives for the process, like the plugins it loads.
    return new PluginRegistry(std::vector<std::filesystem::path>{plugin_dir()});
  }();
  return *instance;
}

}  // namespace haptic::test
