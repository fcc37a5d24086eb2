// haptic plugins [--json]: what the registry finds, and what it refused.
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "haptic/device_profile.hpp"

namespace haptic::cli::plugins_command {
namespace {

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("plugins", "List the plugins found on the search path");
  struct Options {
    bool json = false;
    SceneOptions scene;  // only plugin_paths is used
  };
  auto options = std::make_shared<Options>();
  cmd->add_flag("--json", options->json, "Print JSON instead of a table");
  cmd->add_option("--plugin-path", options->scene.plugin_paths, "Extra plugin directory")->type_name("DIR");
  cmd->callback([options] {
    PluginRegistry& r = registry(options->scene);
    r.scan();
    const auto plugins = r.plugins();
    if (options->json) {
      nlohmann::json out;
      out["plugins"] = nlohmann::json::array();
      for (const auto& p : plugins) {
        nlohmann::json keys = nlohmann::json::array();
        const std::span<const ConfigKey> own(p.descriptor->keys, p.descriptor->key_count);
        // A device accepts the core's profile and simulation keys too.
        const std::vector<ConfigKey> all =
            p.kind == PluginKind::device ? device_keys(own) : std::vector<ConfigKey>(own.begin(), own.end());
        for (const ConfigKey& k : all) {
          keys.push_back({{"name", k.name}, {"unit", k.unit}, {"default", k.default_value},
                          {"description", k.description}});
        }
        out["plugins"].push_back({{"name", p.name}, {"kind", to_string(p.kind)}, {"version", p.version},
                                  {"path", p.path.string()}, {"description", p.description},
                                  {"keys", keys}});
      }
      out["refused"] = nlohmann::json::array();
      for (const auto& f : r.refused()) out["refused"].push_back({{"path", f.path.string()}, {"reason", f.reason}});
      out["search_path"] = nlohmann::json::array();
      for (const auto& d : r.search_path()) out["search_path"].push_back(d.string());
      std::cout << out.dump(2) << "\n";
      return;
    }
    std::printf("%-18s %-11s %-8s %s\n", "NAME", "KIND", "VERSION", "DESCRIPTION");
    for (const auto& p : plugins)
      std::printf("%-18s %-11s %-8s %s\n", p.name.c_str(), to_string(p.kind), p.version.c_str(),
                  p.description.c_str());
    std::printf("\n");
    for (const auto& p : plugins) std::printf("%-18s %s\n", p.name.c_str(), p.path.string().c_str());
    for (const auto& f : r.refused())
      std::fprintf(stderr, "haptic: refused %s: %s\n", f.path.string().c_str(), f.reason.c_str());
    if (plugins.empty()) {
      std::fprintf(stderr, "haptic: no plugins found; searched:");
      for (const auto& d : r.search_path()) std::fprintf(stderr, " %s", d.string().c_str());
      std::fprintf(stderr, "\n");
      exit_with(1);
    }
  });
}

const CommandRegistration registration{"plugins", &setup};

}  // namespace
}  // namespace haptic::cli::plugins_command
