#include "haptic/bench/perf/soak.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "haptic/bench/runner/stabilizer_labels.hpp"
#include "haptic/engine.hpp"
#include "haptic/errors.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/simulation.hpp"
#include "haptic/simulator.hpp"

namespace haptic::bench {
namespace {

// The simulated device's energy terms, J (kinetic, and the right-hand side
// of the balance); NaN when the device keeps no such bookkeeping.
struct Energy {
  double kinetic = std::nan(""), rhs = std::nan(""), scale = 0.0;
};

Energy energy_of(Device& device) {
  Energy e;
  EnergyBalance b;
  const Simulation* simulation = device.simulation();
  if (!simulation || !simulation->energy(b)) return e;
  e.kinetic = b.kinetic_J;
  e.rhs = b.actuator_J + b.operator_J - b.damping_J - b.friction_J - b.end_stop_J;
  for (double term : {b.actuator_J, b.operator_J, b.damping_J, b.friction_J, b.end_stop_J})
    e.scale = std::max(e.scale, std::abs(term));
  return e;
}

}  // namespace

double resident_MiB() {
  std::ifstream statm("/proc/self/statm");
  long long pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0.0;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

std::string SoakReport::failures() const {
  std::ostringstream out;
  if (!stop_reason.empty()) out << "the engine stopped: " << stop_reason << "\n";
  if (tick_allocations > 0) out << tick_allocations << " allocations inside ticks\n";
  // 1 MiB over a warm process: growth, not noise (allocator pages).
  if (rss_end_MiB > rss_warm_MiB + 1.0)
    out << "resident memory grew from " << rss_warm_MiB << " to " << rss_end_MiB << " MiB\n";
  if (energy_residual_J > 1e-9 * std::max(1.0, energy_scale_J))
    out << "energy balance off by " << energy_residual_J << " J (terms up to " << energy_scale_J << " J)\n";
  if (swap_step_N > swap_step_bound_N)
    out << "a swap stepped the force by " << swap_step_N << " N, above its bound " << swap_step_bound_N << " N\n";
  return out.str();
}

SoakReport run_soak(const BenchScene& base, PluginRegistry& registry, const SoakOptions& o,
                    const std::function<std::size_t()>& allocations, const std::function<void(double)>& progress) {
  SoakReport r;
  std::vector<std::string> labels = o.stabilizers;
  if (labels.empty() && base.bench.contains("stabilizers"))
    for (const auto& l : base.bench["stabilizers"]) labels.push_back(l.get<std::string>());
  if (labels.empty()) labels.push_back(base.scene.devices[0].stabilizer.plugin);
  const nlohmann::json settings = base.bench.value("settings", nlohmann::json::object());
  for (const auto& l : labels) check_label(l, settings, registry, base.file.string());
  if (!(base.scene.duration_s > 0.0)) throw SceneError(base.file.string() + ": duration: a soak needs one > 0");
  SharedRegistry shared{registry, {}};

  const auto wall_start = std::chrono::steady_clock::now();
  double largest_plain_step = 0.0, next_memory = 0.0;
  bool warm = false;
  while (r.simulated_s < o.simulated_s && r.stop_reason.empty()) {
    // One segment: the scene with the next hand of the population, starting
    // with the next stabilizer label.
    RunSpec spec;  // the scene's own stiffness
    spec.stabilizer = labels[r.segments % labels.size()];
    spec.operator_sample = static_cast<int>(r.segments % static_cast<std::size_t>(std::max(1, o.operators)));
    const Scene scene = scene_for_run(base.scene, spec, settings, shared);
    Simulator sim(build_rig(scene, registry));
    Engine& engine = sim.rig().engine(0);
    ServoChannel& channel = sim.channel();  // the swaps go in as an application's would
    const DeviceInfo info = engine.device().info();
    const double T = 1.0 / info.rate_hz, blend = engine.options().swap_blend_s;
    const double blend_step = blend > 0.0 ? 2.0 * info.max_force_N * T / blend : info.max_force_N;
    sim.start();
    const Energy e0 = energy_of(engine.device());
    const auto ticks = static_cast<std::size_t>(
        std::llround(std::min(scene.duration_s, o.simulated_s - r.simulated_s) * info.rate_hz));
    if (ticks == 0) break;  // less than half a tick left
    std::size_t next_swap = static_cast<std::size_t>(std::llround(o.swap_every_s * info.rate_hz));
    std::size_t blend_until = 0, label = r.segments % labels.size();
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (std::size_t n = 0; n < ticks; ++n) {
      if (n == next_swap && labels.size() > 1 && o.swap_every_s > 0.0) {
        // Off the tick: building the next stabilizer allocates.
        label = (label + 1) % labels.size();
        RunSpec next = spec;
        next.stabilizer = labels[label];
        const Scene with_next = scene_for_run(base.scene, next, settings, shared);
        channel.collect();
        if (!channel.request_swap(build_stabilizer(with_next, with_next.devices[0].stabilizer, registry, info),
                                  labels[label]))
          throw Error("soak: the servo channel's queue is full");
        ++r.swaps;
        blend_until = n + static_cast<std::size_t>(std::ceil(blend / T)) + 1;
        next_swap += static_cast<std::size_t>(std::llround(o.swap_every_s * info.rate_hz));
      }
      const std::size_t before = allocations();
      const bool ok = sim.step(T);
      r.tick_allocations += allocations() - before;
      if (!ok) {
        r.stop_reason = scene.file.filename().string() + ", operator sample " +
                        std::to_string(spec.operator_sample) + ": " + engine.fault();
        break;
      }
      const Eigen::Vector3d f = engine.last().applied_force_N;
      const double step = n > 0 ? (f - previous).norm() : 0.0;
      previous = f;
      if (n < blend_until)
        r.swap_step_N = std::max(r.swap_step_N, step);
      else
        largest_plain_step = std::max(largest_plain_step, step);
      r.swap_step_bound_N = largest_plain_step + blend_step;
      ++r.ticks;
    }
    sim.finish();  // the last period's physics, then zero force
    const Energy e1 = energy_of(engine.device());
    if (std::isfinite(e1.rhs) && std::isfinite(e0.rhs)) {
      r.energy_residual_J = std::max(r.energy_residual_J, std::abs((e1.kinetic - e0.kinetic) - (e1.rhs - e0.rhs)));
      r.energy_scale_J = std::max(r.energy_scale_J, e1.scale);
    }
    r.simulated_s += static_cast<double>(ticks) * T;
    ++r.segments;
    if (!warm || r.simulated_s >= next_memory) {
      const double rss = resident_MiB();
      if (!warm) r.rss_warm_MiB = rss;
      warm = true;
      r.rss_max_MiB = std::max(r.rss_max_MiB, rss);
      r.rss_end_MiB = rss;
      next_memory = r.simulated_s + o.memory_every_s;
    }
    if (progress) progress(std::min(1.0, r.simulated_s / o.simulated_s));
  }
  r.rss_end_MiB = resident_MiB();
  r.rss_max_MiB = std::max(r.rss_max_MiB, r.rss_end_MiB);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace haptic::bench
