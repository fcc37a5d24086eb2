// The early stop of a run: a verdict of a prefix is given only where it is
// the whole run's (early_verdict.hpp), and simulate() stopped there gives the
// verdict and reason of the run simulated to its end.
#include <catch2/catch.hpp>

#include <cmath>

#include "haptic/bench/metrics/early_verdict.hpp"
#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/scene.hpp"
#include "test_paths.hpp"

using namespace haptic::bench;

namespace {

// The flat surface's plain spring with operator sample `op` (0: the scene's own
// hand, whose script leaves the wall before the run's 10 s end) at stiffness k.
RunOutcome flat_wall_run(double k_N_per_m, int op, bool stop_once_unstable) {
  static SharedRegistry shared{haptic::test::registry(), {}};
  const haptic::Scene base = haptic::load_scene(haptic::test::scene_path("paper/flat_surface.json"), {});
  const haptic::Scene scene = scene_for_run(base, RunSpec{0, 0, "none", k_N_per_m, 0, op}, {}, shared);
  return simulate(scene, shared, false, {}, 0, stop_once_unstable);
}

// The first n ticks of a trace.
ContactTrace prefix(const ContactTrace& t, std::size_t n) {
  ContactTrace p = t;
  for (auto* v : {&p.time_s, &p.penetration_m, &p.force_N, &p.touching, &p.saturated, &p.normal_x, &p.normal_y,
                  &p.normal_z, &p.force_x_N, &p.force_y_N, &p.force_z_N, &p.x_m, &p.y_m, &p.z_m,
                  &p.actuator_energy_J, &p.dissipated_energy_J, &p.kinetic_energy_J})
    if (v->size() > n) v->resize(n);
  for (auto* v : {&p.object, &p.operator_segment})
    if (v->size() > n) v->resize(n);
  return p;
}

// The index of the first tick after the first run of hold segments.
std::size_t end_of_first_hold(const ContactTrace& t, const MetricsContext& c) {
  bool holding = false;
  for (std::size_t i = 0; i < t.operator_segment.size(); ++i) {
    const bool h = c.hold_segments.count(t.operator_segment[i]) > 0;
    if (holding && !h) return i;
    holding = h;
  }
  return t.size();
}

}  // namespace

TEST_CASE("early verdict: only a prefix with every phase closed and one unstable has one", "[bench][early_verdict]") {
  // 20 N/mm on the plain spring is far above this device's passivity bound (1 N/mm).
  const RunOutcome full = flat_wall_run(20000.0, 0, false);
  REQUIRE_FALSE(full.metrics.stable);
  REQUIRE(full.stop_reason.empty());
  const std::size_t cut = end_of_first_hold(full.trace, full.context);
  REQUIRE(cut < full.trace.size());
  // Inside the hold segments the last phase is open: no verdict yet, even a tick before.
  CHECK_FALSE(unstable_before_end(prefix(full.trace, cut), full.context).has_value());
  // One tick past them it is the whole run's.
  const auto early = unstable_before_end(prefix(full.trace, cut + 1), full.context);
  REQUIRE(early.has_value());
  const RunVerdict whole = judge_run(full.trace, full.context);
  CHECK(early->kind == whole.kind);
  CHECK(early->reason == whole.reason);
  CHECK(early->reason == full.metrics.stability_reason);

  // A stable run has none anywhere.
  const RunOutcome calm = flat_wall_run(500.0, 0, false);
  REQUIRE(calm.metrics.stable);
  const std::size_t calm_cut = end_of_first_hold(calm.trace, calm.context);
  REQUIRE(calm_cut < calm.trace.size());
  CHECK_FALSE(unstable_before_end(prefix(calm.trace, calm_cut + 1), calm.context).has_value());
  CHECK_FALSE(unstable_before_end(calm.trace, calm.context).has_value());
}

TEST_CASE("simulate: a run stopped once unstable has the verdict of the run to its end", "[bench][early_verdict]") {
  // Bouncing at 20 N/mm, force chatter at 6 N/mm (the plain spring's bound is 1 N/mm).
  for (const double k : {20000.0, 6000.0}) {
    INFO("K " << k);
    const RunOutcome full = flat_wall_run(k, 0, false);
    const RunOutcome stopped = flat_wall_run(k, 0, true);
    REQUIRE_FALSE(full.metrics.stable);
    CHECK_FALSE(full.stopped_early);
    CHECK(stopped.stopped_early);
    CHECK(stopped.ticks < full.ticks);
    CHECK(stopped.stop_reason.empty());
    CHECK(stopped.metrics.stable == full.metrics.stable);
    CHECK(stopped.metrics.instability == full.metrics.instability);
    CHECK(stopped.metrics.stability_reason == full.metrics.stability_reason);
  }
  // A stable run is simulated to its end, with the same figures; so is one
  // whose contact phase is still open at the end (a population sample's longer script).
  const RunOutcome full = flat_wall_run(500.0, 0, false);
  const RunOutcome watched = flat_wall_run(500.0, 0, true);
  REQUIRE(full.metrics.stable);
  CHECK_FALSE(watched.stopped_early);
  CHECK(watched.ticks == full.ticks);
  CHECK(watched.metrics.stability_reason == full.metrics.stability_reason);
  CHECK(watched.metrics.displayed_stiffness == full.metrics.displayed_stiffness);
  const RunOutcome open = flat_wall_run(20000.0, 1, true);
  CHECK_FALSE(open.metrics.stable);
  CHECK_FALSE(open.stopped_early);
  CHECK(open.ticks == full.ticks);
}
