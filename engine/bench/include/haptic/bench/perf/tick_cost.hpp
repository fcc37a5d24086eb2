#pragma once
// Compute time of one servo tick (read, collision, stabilizer, safety,
// write) for a scene, measured tick by tick on the monotonic clock while the
// scene runs as fast as possible. The figure that must fit in the period.
#include <cstddef>

#include "haptic/registry.hpp"
#include "haptic/scene.hpp"

namespace haptic::bench {

struct TickCost {
  std::size_t ticks = 0;
  double p50_us = 0.0, p99_us = 0.0, p99_9_us = 0.0, max_us = 0.0;
};

// Runs `simulated_s` seconds (0 = the scene's duration) of the scene.
TickCost measure_tick_cost(const Scene& scene, PluginRegistry& registry, double simulated_s = 0.0);

}  // namespace haptic::bench
