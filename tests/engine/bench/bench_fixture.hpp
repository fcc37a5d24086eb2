#pragma once
// A small benchmark matrix over the paper's flat surface and its report, for
// the runner and population tests.
#include <optional>
#include <string>
#include <vector>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/report/report.hpp"
#include "haptic/bench/runner/run_matrix.hpp"
#include "test_paths.hpp"

namespace haptic::test {

struct Bench {
  std::vector<bench::BenchScene> scenes;
  std::vector<bench::SceneMatrix> matrix;
};

// flat_surface.json with `overrides`, the given stabilizers and stiffness.
inline Bench flat_surface_bench(std::vector<std::string> overrides, std::vector<std::string> stabilizers,
                                std::vector<double> stiffness) {
  Bench b;
  const auto file = scene_path("paper/flat_surface.json");
  b.scenes.push_back(bench::load_bench_scene(file, overrides));
  bench::SceneMatrix m;
  m.scene = file;
  m.overrides = std::move(overrides);
  m.stabilizers = std::move(stabilizers);
  m.stiffness = std::move(stiffness);
  m.settings = b.scenes[0].bench["settings"];
  b.matrix.push_back(m);
  return b;
}

// The report of the whole matrix, or of one slice of it.
inline nlohmann::json run_bench(const Bench& b, std::optional<bench::Shard> shard, int jobs) {
  const auto all = bench::expand(b.matrix);
  const auto runs = shard ? bench::slice(all, *shard) : all;
  bench::RunnerOptions o;
  o.jobs = jobs;
  o.progress = false;
  return bench::make_report(b.matrix, all.size(), bench::run_matrix(b.scenes, b.matrix, runs, registry(), o), shard);
}

}  // namespace haptic::test
