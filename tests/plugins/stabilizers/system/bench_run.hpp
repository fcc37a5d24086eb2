#pragma once
// One benchmark run of a scene under a stabilizer label, through the whole
// engine and the benchmark's metrics, for the stabilizer system tests.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/runner/bench_runner.hpp"
#include "test_paths.hpp"

namespace haptic::test {

// `settings` maps labels to plugin settings, as a scene's "_bench.settings".
// `record` keeps the engine's per-tick log (device and stabilizer signals) in
// RunOutcome::recorder, one row per trace tick.
inline bench::RunOutcome bench_run(const std::string& scene, const std::string& label, double stiffness_N_per_m,
                                   int operator_sample, const nlohmann::json& settings,
                                   const std::vector<std::string>& overrides = {}, bool record = false) {
  static bench::SharedRegistry shared{registry(), {}};
  const bench::BenchScene base = bench::load_bench_scene(scene_path(scene), overrides);
  bench::RunSpec spec;
  spec.stabilizer = label;
  spec.stiffness = stiffness_N_per_m;
  spec.operator_sample = operator_sample;
  return bench::simulate(bench::scene_for_run(base.scene, spec, settings, shared), shared, record);
}

}  // namespace haptic::test
