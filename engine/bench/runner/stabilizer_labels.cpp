#include "haptic/bench/runner/stabilizer_labels.hpp"

#include <algorithm>

#include "haptic/bench/report/table.hpp"
#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/hints.hpp"
#include "haptic/errors.hpp"

namespace haptic::bench {

const nlohmann::json& standard_labels() {
  // The configurations the paper's comparisons name (docs/stabilizers.md says what each key does).
  static const nlohmann::json labels = {
      {"tdpa_window", {{"plugin", "tdpa"}, {"velocity", "window"}}},
      {"tdpa_reference", {{"plugin", "tdpa"}, {"controller", "reference"}}},
      {"sfa_budget", {{"plugin", "sfa"}, {"offset_update", "energy_budget"}}},
      {"sfa_every_sample", {{"plugin", "sfa"}, {"offset_update", "every_sample"}}},
      {"extended_sfa_literal", {{"plugin", "extended_sfa"}, {"energy_guard", false}, {"rebound", "plain_sfa"}}},
      {"extended_sfa_rebound", {{"plugin", "extended_sfa"}, {"rebound", "resume"}}},
      {"extended_sfa_budget", {{"plugin", "extended_sfa"}, {"offset_update", "energy_budget"}}},
      {"extended_sfa_every_sample", {{"plugin", "extended_sfa"}, {"offset_update", "every_sample"}}},
  };
  return labels;
}

nlohmann::json with_standard_labels(const nlohmann::json& scene_settings) {
  nlohmann::json out = scene_settings.is_object() ? scene_settings : nlohmann::json::object();
  for (const auto& [label, settings] : standard_labels().items())
    if (!out.contains(label)) out[label] = settings;
  return out;
}

void check_label(const std::string& label, const nlohmann::json& settings, PluginRegistry& registry,
                 const std::string& where) {
  const std::string plugin = plugin_of(label, settings);
  std::string refused;  // the registry's account of plugin files it refused (a wrong ABI, ...)
  try {
    registry.get(PluginKind::stabilizer, plugin);
    return;
  } catch (const PluginError& e) {
    if (plugin != label) throw PluginError(where + ": label \"" + label + "\": " + e.what());
    const std::string message = e.what();
    if (const auto at = message.find("refused "); at != std::string::npos) refused = "; " + message.substr(at);
  }
  std::vector<std::string> plugins, labels;
  for (const auto& p : registry.plugins())
    if (p.kind == PluginKind::stabilizer) plugins.push_back(p.name);
  for (const auto& [name, value] : settings.items())
    if (value.is_object() && value.contains("plugin")) labels.push_back(name);
  std::vector<std::string> names = plugins;
  names.insert(names.end(), labels.begin(), labels.end());
  const auto list = [](const std::vector<std::string>& items) {
    std::string out;
    for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
    return out.empty() ? std::string("none") : out;
  };
  throw PluginError(where + ": unknown stabilizer \"" + label + "\"" + did_you_mean(label, names) +
              " (plugins: " + list(plugins) + "; labels: " + list(labels) + ")" + refused);
}

std::string labels_table(const nlohmann::json& settings) {
  Table t({"label", "plugin", "settings"});
  for (const auto& [label, value] : settings.items()) {
    if (!value.is_object() || !value.contains("plugin")) continue;
    nlohmann::json rest = value;
    rest.erase("plugin");
    t.add_row({label, value["plugin"].get<std::string>(), rest.dump()});
  }
  return t.render();
}

}  // namespace haptic::bench
