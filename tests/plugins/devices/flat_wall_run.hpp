#pragma once
// The flat-wall comparison both vendor plugins' tests make: the scene run
// through a device plugin (on its stand-in library) for a second, logged,
// against the same scene on the simulated device.
#include <cstddef>
#include <vector>

#include "haptic/recorder.hpp"
#include "haptic/scene.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/simulator.hpp"
#include "test_paths.hpp"

namespace haptic::test {

struct FlatWallRun {
  RunReport report;
  std::vector<double> y_m, fy_N;
};

inline FlatWallRun run_flat_wall(const Scene& scene, bool realtime, double duration_s = 1.0) {
  auto engine = build_engine(scene, registry());
  Simulator sim(*engine);
  const Recorder& recorder =
      sim.record(static_cast<std::size_t>(duration_s * engine->device().info().rate_hz) + 16);
  RunOptions options;
  options.duration_s = duration_s;
  options.realtime = realtime;
  FlatWallRun r;
  r.report = sim.run(options);
  r.y_m = recorder.series("y_m");
  r.fy_N = recorder.series("fy_N");
  return r;
}

}  // namespace haptic::test
