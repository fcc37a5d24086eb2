#pragma once
// Stability maps: a scene run over a grid of two of its values (any --set
// path: operator.grip_damping, objects.0.material.stiffness, ...), per
// stabilizer, each grid point judged by the classifier. One figure shows
// where each controller works.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/runner/run_matrix.hpp"
#include "haptic/registry.hpp"

namespace haptic::bench {

struct MapAxis {
  std::string path;            // a dotted scene path, as for --set
  std::vector<double> values;  // SI
  std::string unit;            // the unit the values were written in ("N/mm"), for the axis; "" when bare
};

// "PATH=LO:HI[:N]" (LO, HI quantities, "0.5 N/mm:20 N/mm"; a unit written
// once, after HI or at the very end, applies to both: "0.5:20 N/mm:8",
// "0.5:20:8 N/mm"; N points, default 8; log spacing when LO > 0 and
// HI / LO >= 10, linear otherwise). Throws Error.
MapAxis parse_map_axis(const std::string& text, const std::string& option);
// SI per unit of the axis's written unit (1 when it was bare): value / scale is what the user wrote.
double axis_scale(const MapAxis& axis);

struct MapOptions {
  std::vector<std::string> stabilizers;
  std::vector<std::string> overrides;
  nlohmann::json settings = nlohmann::json::object();
  double duration_s = 0;  // 0 = the scene's
  int jobs = 1;
  bool progress = false;
  // Slice I of N: only the grid rows r (one stabilizer's points at one y;
  // r = stabilizer * y points + y index) with in_shard(r).
  std::optional<Shard> shard;
};

// {"map": {"scene", "x": {path, values}, "y": {...}, "stabilizers", "overrides", "duration"; "shard" in a slice},
//  "points": [{"stabilizer", "x", "y", "stable", "instability", "felt_vibration",
//  "displayed_stiffness", "reason"}...]} in stabilizer, y, x order.
nlohmann::json stability_map(const std::filesystem::path& scene, const MapAxis& x, const MapAxis& y,
                             PluginRegistry& registry, const MapOptions& options);

// The JSON of `map --shard` slices (files[i] names slices[i] in messages)
// joined into the unsplit map's JSON, byte for byte (slice_merge.hpp).
// Throws Error naming the file: another scene, axes or options, a row twice
// or missing.
nlohmann::json merge_maps(const std::vector<nlohmann::json>& slices, const std::vector<std::string>& files);

// One heat map per stabilizer, coloured by the instability kind, its axes in
// the units they were written in, in each of `formats` ("png", "svg").
std::vector<std::filesystem::path> map_plots(const nlohmann::json& map, const std::filesystem::path& dir,
                                             const std::vector<std::string>& formats);

}  // namespace haptic::bench
