#include "haptic/bench/perf/tick_cost.hpp"

#include <cmath>

#include "haptic/errors.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/simulator.hpp"

namespace haptic::bench {

TickCost measure_tick_cost(const Scene& scene, PluginRegistry& registry, double simulated_s) {
  Simulator sim(build_rig(scene, registry));
  if (!sim.rig().engine(0).device().simulation())
    throw Error("tick cost of " + scene.name + ": needs a simulated device");
  RunOptions run;
  run.duration_s = simulated_s > 0 ? simulated_s : scene.duration_s;
  // The device's physics is advanced between ticks and not part of the cost.
  sim.measure_tick_cost(static_cast<std::size_t>(std::llround(run.duration_s / sim.nominal_period_s())) + 1);
  const RunReport report = sim.run(run);
  if (!report.stop_reason.empty()) throw Error("tick cost of " + scene.name + ": the run stopped: " + report.stop_reason);
  const TimeStats cost = sim.tick_cost();
  TickCost out;
  out.ticks = report.ticks;
  out.p50_us = cost.p50_us;
  out.p99_us = cost.p99_us;
  out.p99_9_us = cost.p99_9_us;
  out.max_us = cost.max_us;
  return out;
}

}  // namespace haptic::bench
