#pragma once
// How fast a scene simulates: simulated seconds per wall-clock second when
// the Simulator drives the engine as fast as it can (one thread; the
// per-tick recorder off unless asked for).
#include <cstddef>

#include "haptic/registry.hpp"
#include "haptic/scene.hpp"

namespace haptic::bench {

struct SimulationSpeedOptions {
  double simulated_s = 0.0;  // per repeat; 0 = the scene's duration
  int repeats = 3;           // fresh engine each time; the best is reported
  bool record = false;       // the per-tick recorder on, with room for every tick
};

struct SimulationSpeed {
  double simulated_s = 0.0;        // per repeat
  std::size_t ticks = 0;           // per repeat
  double best_wall_s = 0.0;        // fastest repeat
  double x_realtime = 0.0;         // simulated_s / best_wall_s
  double median_x_realtime = 0.0;  // over the repeats
  double ns_per_tick = 0.0;        // best_wall_s / ticks
  // The same from the thread's CPU time (robust on a loaded machine, where
  // wall time also counts the time other processes held the core).
  double cpu_x_realtime = 0.0;     // best over the repeats
  double cpu_ns_per_tick = 0.0;
  std::size_t recorded_columns = 0;  // the recorder's row width (0 with it off)
  std::size_t recorded_rows = 0, dropped_rows = 0;  // of the last repeat
};

// Builds the scene's engine `repeats` times and runs each for simulated_s.
// Throws what build_rig throws, and haptic::Error when a run stops
// early on a fault.
SimulationSpeed measure_simulation_speed(const Scene& scene, PluginRegistry& registry,
                                         const SimulationSpeedOptions& options = {});

}  // namespace haptic::bench
