#pragma once
// Stabilizer labels: a name for a plugin with settings ("sfa_budget" is
// sfa with offset_update = energy_budget), usable wherever a bench, a map,
// a Z-width search or a soak names a stabilizer. The standard labels work
// in every scene; a scene's "_bench.settings" adds its own or redefines one
// (docs/scenes.md, "Benchmark sections").
#include <string>

#include <nlohmann/json.hpp>

#include "haptic/registry.hpp"

namespace haptic::bench {

// {label: {"plugin": NAME, key: value, ...}} of every standard label.
const nlohmann::json& standard_labels();

// A scene's "_bench.settings" with the standard labels it does not define.
nlohmann::json with_standard_labels(const nlohmann::json& scene_settings);

// Checks that `label` is a label of `settings` or a stabilizer plugin; an
// unknown name throws PluginError starting with `where`, with "did you mean" over
// the plugins and the labels, and both lists.
void check_label(const std::string& label, const nlohmann::json& settings, PluginRegistry& registry,
                 const std::string& where);

// The labels of `settings` as a table: label, plugin, settings (`haptic bench labels`).
std::string labels_table(const nlohmann::json& settings);

}  // namespace haptic::bench
