#include "haptic/bench/perf/simulation_speed.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <vector>

#include "haptic/errors.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/simulator.hpp"

namespace haptic::bench {
namespace {
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

SimulationSpeed measure_simulation_speed(const Scene& scene, PluginRegistry& registry,
                                         const SimulationSpeedOptions& options) {
  using Clock = std::chrono::steady_clock;
  SimulationSpeed out;
  out.simulated_s = options.simulated_s > 0.0 ? options.simulated_s : scene.duration_s;
  const int repeats = std::max(1, options.repeats);
  std::vector<double> speeds;
  for (int k = 0; k < repeats; ++k) {
    Simulator sim(build_rig(scene, registry));
    if (options.record) {
      const double rate_hz = 1.0 / sim.nominal_period_s();
      const auto rows = static_cast<std::size_t>(std::ceil(out.simulated_s * rate_hz)) + 1;
      out.recorded_columns = sim.record(rows).columns().size();
    }
    RunOptions run_options;
    run_options.duration_s = out.simulated_s;
    run_options.realtime = false;
    const double cpu_start = thread_cpu_s();
    const auto start = Clock::now();
    const RunReport report = sim.run(run_options);
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    const double cpu = thread_cpu_s() - cpu_start;
    if (!report.stop_reason.empty())
      throw Error("simulation speed of " + scene.name + ": the run stopped early: " + report.stop_reason);
    out.ticks = report.ticks;
    if (const Recorder* recorder = sim.recorder()) {
      out.recorded_rows = recorder->rows();
      out.dropped_rows = recorder->dropped();
    }
    const double simulated = report.simulated_s;
    speeds.push_back(wall > 0.0 ? simulated / wall : 0.0);
    if (k == 0 || wall < out.best_wall_s) out.best_wall_s = wall;
    if (cpu > 0.0) out.cpu_x_realtime = std::max(out.cpu_x_realtime, simulated / cpu);
  }
  std::sort(speeds.begin(), speeds.end());
  out.x_realtime = speeds.back();
  out.median_x_realtime = speeds[speeds.size() / 2];
  out.ns_per_tick = out.ticks ? out.best_wall_s * 1e9 / static_cast<double>(out.ticks) : 0.0;
  out.cpu_ns_per_tick = out.cpu_x_realtime > 0.0 && out.ticks
                            ? out.simulated_s / out.cpu_x_realtime / static_cast<double>(out.ticks) * 1e9
                            : 0.0;
  return out;
}

}  // namespace haptic::bench
