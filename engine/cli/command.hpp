#pragma once
// Subcommands of `haptic` register themselves: each file defines one
// subcommand and a static CommandRegistration, so adding a command touches
// no other file.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/registry.hpp"
#include "haptic/scene.hpp"

namespace haptic::cli {

using CommandSetup = void (*)(CLI::App& app);

std::vector<CommandSetup>& command_setups();

struct CommandRegistration {
  explicit CommandRegistration(CommandSetup setup) { command_setups().push_back(setup); }
};

// Options every scene command shares.
struct SceneOptions {
  std::string scene;
  std::vector<std::string> overrides;     // --set PATH=VALUE
  std::vector<std::string> plugin_paths;  // --plugin-path DIR
  int operator_sample = 0;                // --operator-sample K (0: the scene's own operator)
};
void add_scene_options(CLI::App& command, SceneOptions& options);

// The scene with its overrides and its operator population sample, and a registry that also searches the
// scene's and the command line's plugin directories.
Scene load(const SceneOptions& options);
PluginRegistry& registry(const SceneOptions& options);
// The scene with its "_bench" and "_claims" sections (no population sample),
// its plugin directories added to `registry`.
bench::BenchScene load_bench(const SceneOptions& options, PluginRegistry& registry);

// "a,b,,c" -> {"a", "b", "c"}: comma-separated option values.
std::vector<std::string> split_list(const std::string& text);

// Exit with `code` after a message was printed.
[[noreturn]] void exit_with(int code);

}  // namespace haptic::cli
