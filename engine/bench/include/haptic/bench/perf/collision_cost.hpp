#pragma once
// Per-tick cost of a collision backend: the HIP follows a path tick by tick
// and each CollisionBackend::query (collision + proxy) is timed on the
// monotonic clock. Backends are built through the plugin registry, so any
// collision plugin can be measured. A hand-written analytic plane query is
// timed the same way as the baseline.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "haptic/registry.hpp"
#include "haptic/scene_object.hpp"

namespace haptic::bench {

struct CollisionCase {
  std::string name;
  long long triangles = 0;               // 0 for analytic shapes
  std::vector<SceneObject> objects;      // mesh files absolute
  nlohmann::json collision;              // the scene's collision section ({"plugin": "bullet", ...})
  std::vector<Eigen::Vector3d> approach; // untimed ticks that bring the HIP into contact
  std::vector<Eigen::Vector3d> path;     // timed ticks, one HIP position each
};

struct CollisionCost {
  std::string name;
  long long triangles = 0;
  std::size_t ticks = 0;
  std::size_t contact_ticks = 0;  // ticks that reported >= 1 contact
  double p50_us = 0.0, p99_us = 0.0, max_us = 0.0;  // per tick, timer overhead removed
  double mean_us = 0.0;           // per call, timed in chunks (median chunk), no per-tick clock
  double ratio_to_plane = 0.0;    // mean_us / the analytic plane's mean_us
};

struct CollisionCostReport {
  std::vector<CollisionCost> cases;
  CollisionCost analytic_plane;   // the hand-written baseline
  double timer_overhead_us = 0.0; // median cost of one clock read, subtracted
};

// The standard cases: the CHAI3D comparison (UV spheres of radius 5 cm,
// 23 x 23 = 1,058, 71 x 71 = 10,082 and 224 x 224 = 100,352 triangles, the
// HIP 1 mm inside sliding at 8 cm/s on a tilted great circle; one case per
// entry of backends["meshes"]), a plane and an infinite cylinder (r 6.5 cm)
// with the same 1 mm / 8 cm/s slide (backends["primitives"]). The backends
// are data (scenes/perf/collision_cost.json), so any collision plugin can be
// measured; `where` names them in messages. Mesh files are written into
// work_dir. `ticks` = timed ticks per case (1 kHz).
std::vector<CollisionCase> standard_collision_cases(const std::filesystem::path& work_dir, std::size_t ticks,
                                                    const nlohmann::json& backends, const std::string& where);

// Builds each case's backend through `registry` and times it. Throws what
// the registry throws (unknown plugin, bad configuration).
CollisionCostReport measure_collision_cost(const std::vector<CollisionCase>& cases, PluginRegistry& registry);

// {"cases": [{"name", "triangles", "p50_us", "p99_us", "max_us", "mean_us",
//   "ratio_to_analytic_plane", "ticks", "contact_ticks"}, ...],
//  "analytic_plane": {...}, "timer_overhead_us": x}
nlohmann::json to_json(const CollisionCostReport& report);

// A fixed-width table of the same figures, one line per case.
std::string format_collision_cost(const CollisionCostReport& report);

}  // namespace haptic::bench
