#pragma once
// Where tests find the source tree, the build tree and the built plugins.
#include <filesystem>

#include "haptic/registry.hpp"

namespace haptic::test {

inline std::filesystem::path source_dir() { return HAPTIC_TEST_SOURCE_DIR; }
inline std::filesystem::path binary_dir() { return HAPTIC_TEST_BINARY_DIR; }
inline std::filesystem::path plugin_dir() { return HAPTIC_TEST_PLUGIN_DIR; }
inline std::filesystem::path scene_path(const std::string& name) { return source_dir() / "scenes" / name; }

// A registry that searches only the build tree's plugin directory.
PluginRegistry& registry();

}  // namespace haptic::test
