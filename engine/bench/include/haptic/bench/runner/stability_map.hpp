#pragma once
// Stability maps: a scene run over a grid of two of its values (any --set
// path: operator.grip_damping, objects.0.material.stiffness, ...), per
// stabilizer, each grid point judged by the classifier. One figure shows
// where each controller works.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/registry.hpp"

namespace haptic::bench {

struct MapAxis {
  std::string path;            // a dotted scene path, as for --set
  std::vector<double> values;  // SI
};

// "PATH=LO:HI[:N]" (LO, HI quantities, "0.1" or "2 N*s/m"; N points, default
// 8; log spacing when LO > 0 and HI / LO >= 10, linear otherwise). Throws Error.
MapAxis parse_map_axis(const std::string& text, const std::string& option);

struct MapOptions {
  std::vector<std::string> stabilizers;
  std::vector<std::string> overrides;
  nlohmann::json settings = nlohmann::json::object();
  double duration_s = 0;  // 0 = the scene's
  int jobs = 1;
  bool progress = false;
};

// {"map": {"scene", "x": {path, values}, "y": {...}, "stabilizers"},
//  "points": [{"stabilizer", "x", "y", "stable", "instability", "felt_vibration",
//  "displayed_stiffness", "reason"}...]} in stabilizer, y, x order.
nlohmann::json stability_map(const std::filesystem::path& scene, const MapAxis& x, const MapAxis& y,
                             PluginRegistry& registry, const MapOptions& options);

// One heat map per stabilizer, coloured by the instability kind, PNG and SVG.
std::vector<std::filesystem::path> map_plots(const nlohmann::json& map, const std::filesystem::path& dir);

}  // namespace haptic::bench
