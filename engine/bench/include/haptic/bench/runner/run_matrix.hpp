#pragma once
// The run matrix of a benchmark: scene x stiffness x stabilizer x seed, in
// a fixed order, and its slices for --shard I/N.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haptic::bench {

// One scene's part of the matrix.
struct SceneMatrix {
  std::filesystem::path scene;           // as given on the command line
  std::vector<std::string> stabilizers;  // plugin names
  std::vector<double> stiffness;         // N/m; NaN = keep the scene's own stiffness
  int seeds = 1;                         // operator seeds scene.seed, scene.seed + 1, ...
  int operators = 1;                     // operator population samples 0 .. operators - 1 (0 = the scene's hand)
  std::vector<std::string> overrides;    // --set PATH=VALUE
  // Extra keys per stabilizer ("_bench": {"settings": {"sfa": {...}}} in the scene).
  nlohmann::json settings = nlohmann::json::object();
};

struct RunSpec {
  std::size_t index = 0;  // position in the whole matrix
  std::size_t scene = 0;  // index into the SceneMatrix list
  std::string stabilizer;
  double stiffness = std::numeric_limits<double>::quiet_NaN();  // N/m; NaN = the scene's own
  int seed_offset = 0;    // 0 .. seeds - 1
  int operator_sample = 0;  // 0 .. operators - 1 (operator_population.hpp)
};

// Every run, scene-major, then stiffness, stabilizer, seed, operator sample.
std::vector<RunSpec> expand(const std::vector<SceneMatrix>& matrix);

// "I/N" with 1 <= I <= N; throws Error on anything else.
struct Shard {
  int index = 1, count = 1;
};
Shard parse_shard(const std::string& text);
// Whether item `index` of a whole is in slice I of N: every N-th item
// starting at I - 1 (bench runs, Z-width (profile, stabilizer) pairs, map rows).
bool in_shard(std::size_t index, const Shard& shard);
// Runs of slice I of N: every N-th run starting at I - 1 (round robin keeps
// the slices balanced when runs of one stabilizer cost alike).
std::vector<RunSpec> slice(const std::vector<RunSpec>& runs, const Shard& shard);

// "1,3,5 N/mm" (a unit on the last item applies to the items without one),
// "1 N/mm,5000 N/m", or "scene" (keep the scene's stiffness). A list with a
// bare number other than 0 and no unit ("1,5") is refused: it would be N/m.
// Throws Error.
std::vector<double> parse_stiffness_list(const std::string& text);
// The same for any quantity of `si_unit` ("0,0.2,0.4 N*s/m"); `option`
// names the list in messages; "scene" is NaN when `scene_allowed`.
std::vector<double> parse_quantity_list(const std::string& text, const char* si_unit, const std::string& option,
                                        bool scene_allowed = false);
// The same from a JSON array of quantities ("5 N/mm", SI numbers, "scene").
std::vector<double> stiffness_list_from_json(const nlohmann::json& list, const std::string& where);

// The matrix as JSON (recorded in reports so that merge can check slices).
nlohmann::json to_json(const std::vector<SceneMatrix>& matrix);

}  // namespace haptic::bench
