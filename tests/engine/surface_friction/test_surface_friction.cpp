// Surface friction (haptic/surface_friction.hpp): a stick point on a
// tangential spring that slips at mu times the rendered normal force,
// against its equations, and end to end on a floor the handle is driven along.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "haptic/engine.hpp"
#include "haptic/recorder.hpp"
#include "haptic/scene.hpp"
#include "haptic/servo_loop.hpp"
#include "haptic/surface_friction.hpp"
#include "test_paths.hpp"

using namespace haptic;
using Eigen::Vector3d;

namespace {

DeviceInfo phantom_like() {
  DeviceInfo d;
  d.rate_hz = 1000.0;
  d.damping_N_s_per_m = 0.5;  // 2 b_m / T = 1000 N/m
  return d;
}

Contact floor_contact(double mu, double stiffness, const Vector3d& point) {
  Contact c;
  c.object = 0;
  c.normal_world = Vector3d::UnitY();
  c.point_world_m = point;
  c.depth_m = 1e-3;
  c.material.stiffness_N_per_m = stiffness;
  c.material.friction = mu;
  return c;
}

}  // namespace

TEST_CASE("friction sticks on a tangential spring of k_t = min(K, 2 b_m/T)", "[friction]") {
  SurfaceFriction friction(phantom_like());
  CHECK(friction.stiffness(5000.0) == Approx(1000.0));
  CHECK(friction.stiffness(400.0) == Approx(400.0));
  const Contact c[] = {floor_contact(0.5, 5000.0, Vector3d::Zero())};
  const Vector3d push(0.0, 5.0, 0.0);  // the stabilizer's force: 5 N along n
  // The first tick of a contact puts the stick point at the HIP: no force.
  CHECK(friction.update(Vector3d(0.0, -1e-3, 0.0), c, push).isZero());
  // 0.1 mm along x (and deeper, which does not count): pulled back by k_t * 0.1 mm.
  const Vector3d f = friction.update(Vector3d(1e-4, -1.2e-3, 0.0), c, push);
  CHECK(f.x() == Approx(-1000.0 * 1e-4));
  CHECK(f.y() == 0.0);
  CHECK(f.z() == 0.0);
}

TEST_CASE("friction slips at mu times the rendered normal force, then sticks again", "[friction]") {
  SurfaceFriction friction(phantom_like());
  const Contact c[] = {floor_contact(0.5, 5000.0, Vector3d::Zero())};
  const Vector3d push(0.3, 1.2, 0.0);  // f_n is its part along n: 1.2 N, mu f_n = 0.6 N
  (void)friction.update(Vector3d(0.0, -1e-3, 0.0), c, push);
  // 2 mm along z would be 2 N of spring: it slips, the force is 0.6 N and the
  // stick point trails by 0.6 N / k_t = 0.6 mm.
  CHECK(friction.update(Vector3d(0.0, -1e-3, 2e-3), c, push).z() == Approx(-0.6));
  // Back by 0.1 mm: stuck, 0.5 mm from the stick point.
  CHECK(friction.update(Vector3d(0.0, -1e-3, 1.9e-3), c, push).z() == Approx(-0.5));
  // A stabilizer that pulls (f . n < 0) allows no friction: it slips to zero.
  CHECK(friction.update(Vector3d(0.0, -1e-3, 1.9e-3), c, Vector3d(0.0, -1.0, 0.0)).isZero());
  CHECK(friction.update(Vector3d(0.0, -1e-3, 1.9e-3), c, push).isZero());
}

TEST_CASE("no friction without mu; objects stick apart; a contact that ends starts afresh", "[friction]") {
  SurfaceFriction friction(phantom_like());
  const Vector3d push(0.0, 5.0, 0.0);
  const Contact none[] = {floor_contact(0.0, 5000.0, Vector3d::Zero())};
  (void)friction.update(Vector3d::Zero(), none, push);
  CHECK(friction.update(Vector3d(1e-3, 0.0, 0.0), none, push).isZero());

  Contact two[] = {floor_contact(0.5, 5000.0, Vector3d::Zero()), floor_contact(0.5, 400.0, Vector3d::Zero())};
  two[1].object = 1;
  (void)friction.update(Vector3d::Zero(), two, push);
  const Vector3d f = friction.update(Vector3d(1e-4, 0.0, 0.0), two, push);
  CHECK(f.x() == Approx(-(1000.0 + 400.0) * 1e-4));
  // Object 1 leaves for a tick, then comes back: its stick point is new
  // (where the HIP is), object 0's is still at x = 0.
  (void)friction.update(Vector3d(1e-4, 0.0, 0.0), std::span<const Contact>(two, 1), push);
  CHECK(friction.update(Vector3d(2e-4, 0.0, 0.0), two, push).x() == Approx(-1000.0 * 2e-4));

  SurfaceFriction unknown{DeviceInfo{}};
  CHECK(unknown.stiffness(5000.0) == Approx(5000.0));

  test::AllocationScope scope;
  for (int i = 0; i < 100; ++i) (void)friction.update(Vector3d(1e-6 * i, 0.0, 0.0), two, push);
  CHECK(scope.allocations() == 0);
}

TEST_CASE("sliding on a floor: friction opposes the motion with mu times the normal force", "[friction][end_to_end]") {
  for (const double mu : {0.5, 0.0}) {
    const std::vector<std::string> overrides = {"objects.0.material.friction=" + std::to_string(mu)};
    const Scene scene = load_scene(test::source_dir() / "tests/fixtures/scenes/friction/slide.json", overrides);
    auto engine = Engine::from_scene(scene, test::registry());
    Recorder rec(engine->record_columns(), 2100);
    RunOptions options;
    options.duration_s = scene.duration_s;
    options.recorder = &rec;
    const RunReport report = run(*engine, options);
    REQUIRE(report.stop_reason.empty());
    const auto t = rec.series("time_s"), x = rec.series("x_m"), e = rec.series("penetration_m");
    const auto fx = rec.series("fx_cmd_N"), fy = rec.series("fy_cmd_N");
    int checked = 0;
    for (std::size_t i = 1; i < t.size(); ++i) {
      // Sliding well past a reversal (x = +-10 mm at t = 0.5, 1.5 s): near the middle.
      if (std::abs(x[i]) > 5e-3 || t[i] < 0.1) continue;
      INFO("mu " << mu << ", t " << t[i] << " s, x " << x[i] * 1e3 << " mm");
      CHECK(fy[i] == Approx(5000.0 * e[i]).margin(1e-9));  // `none`: K e, friction adds nothing normal
      const double v = x[i] - x[i - 1];
      if (v == 0.0) continue;  // the encoder count did not change this tick
      // Coulomb: mu K e against the motion (the stick point trails by
      // mu K e / k_t = 2.5 mm at most, so 5 mm past a reversal it slides).
      const double expected = -std::copysign(mu * 5000.0 * e[i], v);
      CHECK(fx[i] == Approx(expected).margin(1e-9));
      ++checked;
    }
    CHECK(checked > 500);
  }
}
