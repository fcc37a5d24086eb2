#pragma once
// Subcommands of `haptic` register themselves: each file defines one
// subcommand and a static CommandRegistration, so adding a command touches
// no other file. Each file's names live in its own namespace
// (haptic::cli::bench_command, ...), so the files can share one translation
// unit in a unity build.
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/registry.hpp"
#include "haptic/scene.hpp"

namespace haptic::cli {

using CommandSetup = void (*)(CLI::App& app);

// Every registered subcommand, by name; `haptic` sets them up in name order
// (the order of static registrations depends on how the files are linked).
std::vector<std::pair<std::string, CommandSetup>>& command_setups();

struct CommandRegistration {
  CommandRegistration(const char* name, CommandSetup setup) { command_setups().emplace_back(name, setup); }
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

// "a, b,,c" -> {"a", "b", "c"}: comma-separated option values, spaces around them dropped.
std::vector<std::string> split_list(const std::string& text);

// A dimensional option value with its unit ("2 s", "2s", "0.8 N/mm"; a bare
// 0 too), in SI. A bare number is refused with the expected unit and an
// example (units.hpp, command_line_quantity). Throws Error.
double quantity_option(const std::string& text, const char* si_unit, const std::string& option);

// `value` when it is one of `choices`; else an Error naming the option, with
// "did you mean" and the choices.
const std::string& choice_option(const std::string& value, const std::vector<std::string>& choices,
                                 const std::string& option);

// Output paths, checked before any work so that a typo costs a message and
// not a run. A file's folder must exist and the file must be writable (it
// is not left behind when it was not there); a folder is created. Empty
// paths are not asked for and pass. Throw Error naming the option.
void prepare_output_file(const std::string& path, const std::string& option);
void prepare_output_dir(const std::string& path, const std::string& option);

// `COMMAND merge OUT IN...` under `command`: reads the slice files of
// --shard I/N, joins them with `merge` (which names a file it refuses),
// writes OUT and says how many of `items_key` ("cells") it holds. `what`
// ("Z-width run") words the help. The command's callback returns when the
// subcommand was parsed().
using SliceMerge = nlohmann::json (*)(const std::vector<nlohmann::json>& slices, const std::vector<std::string>& files);
CLI::App* add_merge_subcommand(CLI::App& command, SliceMerge merge, const std::string& items_key,
                               const std::string& what);

// Exit with `code` after a message was printed.
[[noreturn]] void exit_with(int code);

}  // namespace haptic::cli
