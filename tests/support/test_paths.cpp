#include "test_paths.hpp"

namespace haptic::test {

PluginRegistry& registry() {
  static PluginRegistry* instance = [] {
    auto* r = new PluginRegistry();  // lives for the process, like the plugins it loads
    r->add_search_dir(plugin_dir());
    return r;
  }();
  return *instance;
}

}  // namespace haptic::test
