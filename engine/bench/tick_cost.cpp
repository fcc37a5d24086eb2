#include "haptic/bench/tick_cost.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "haptic/engine.hpp"
#include "haptic/errors.hpp"

namespace haptic::bench {
namespace {
double now_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}
double quantile(const std::vector<double>& sorted, double q) {
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::min(rank == 0 ? 0 : rank - 1, sorted.size() - 1)];
}
}  // namespace

TickCost measure_tick_cost(const Scene& scene, PluginRegistry& registry, double simulated_s) {
  auto engine = Engine::from_scene(scene, registry);
  if (!engine->device().is_simulated())
    throw Error("tick cost of " + scene.name + ": needs a simulated device");
  const double period = 1.0 / engine->device().info().rate_hz;
  const auto ticks = static_cast<std::size_t>(
      std::llround((simulated_s > 0 ? simulated_s : scene.duration_s) / period));
  std::vector<double> cost_us;
  cost_us.reserve(ticks);
  engine->start();
  for (std::size_t i = 0; i < ticks; ++i) {
    const double start = now_us();
    const bool ok = engine->tick(period);
    cost_us.push_back(now_us() - start);
    if (!ok) throw Error("tick cost of " + scene.name + ": the run stopped: " + engine->fault());
    engine->device().advance(period);  // the device's physics is not part of the tick
  }
  engine->stop();
  TickCost out;
  out.ticks = cost_us.size();
  if (cost_us.empty()) return out;
  std::sort(cost_us.begin(), cost_us.end());
  out.p50_us = quantile(cost_us, 0.5);
  out.p99_us = quantile(cost_us, 0.99);
  out.p99_9_us = quantile(cost_us, 0.999);
  out.max_us = cost_us.back();
  return out;
}

}  // namespace haptic::bench
