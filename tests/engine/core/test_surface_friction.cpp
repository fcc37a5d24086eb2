// Surface friction (haptic/surface_friction.hpp): a stick point on a
// tangential spring that slips at mu times the rendered normal force,
// against its equations, and end to end on a floor the handle is driven along.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/engine.hpp"
#include "haptic/recorder.hpp"
#include "haptic/scene.hpp"
#include "haptic/simulator.hpp"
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

TEST_CASE("friction sticks on a tangential spring of k_t = min(K, 0.8 * 2 b_m/T)", "[friction]") {
  SurfaceFriction friction(phantom_like());
  CHECK(friction.stiffness(5000.0) == Approx(800.0));
  CHECK(friction.stiffness(400.0) == Approx(400.0));
  CHECK(SurfaceFriction(DeviceInfo{}).stiffness(5000.0) == Approx(5000.0));  // b_m unknown: K
  const Contact c[] = {floor_contact(0.5, 5000.0, Vector3d::Zero())};
  const Vector3d push(0.0, 5.0, 0.0);  // the stabilizer's force: 5 N along n
  // The first tick of a contact puts the stick point at the HIP: no force.
  CHECK(friction.update(Vector3d(0.0, -1e-3, 0.0), c, push).isZero());
  // 0.1 mm along x (and deeper, which does not count): pulled back by k_t * 0.1 mm.
  const Vector3d f = friction.update(Vector3d(1e-4, -1.2e-3, 0.0), c, push);
  CHECK(f.x() == Approx(-800.0 * 1e-4));
  CHECK(f.y() == 0.0);
  CHECK(f.z() == 0.0);
  // reset() forgets the stick point.
  friction.reset();
  CHECK(friction.update(Vector3d(5e-4, -1e-3, 0.0), c, push).isZero());
}

TEST_CASE("friction slips at mu times the rendered normal force, then sticks again", "[friction]") {
  SurfaceFriction friction(phantom_like());
  const Contact c[] = {floor_contact(0.5, 5000.0, Vector3d::Zero())};
  const Vector3d push(0.3, 1.2, 0.0);  // f_n is its part along n: 1.2 N, mu f_n = 0.6 N
  (void)friction.update(Vector3d(0.0, -1e-3, 0.0), c, push);
  // 2 mm along z would be 1.6 N of spring: it slips, the force is 0.6 N and
  // the stick point trails by 0.6 N / k_t = 0.75 mm.
  CHECK(friction.update(Vector3d(0.0, -1e-3, 2e-3), c, push).z() == Approx(-0.6));
  // Back by 0.1 mm: stuck, 0.65 mm from the stick point.
  CHECK(friction.update(Vector3d(0.0, -1e-3, 1.9e-3), c, push).z() == Approx(-800.0 * 0.65e-3));
  // A stabilizer that pulls (f . n < 0) allows no friction: it slips to zero.
  CHECK(friction.update(Vector3d(0.0, -1e-3, 1.9e-3), c, Vector3d(0.0, -1.0, 0.0)).isZero());
  CHECK(friction.update(Vector3d(0.0, -1e-3, 1.9e-3), c, push).isZero());
}

TEST_CASE("the normal force is split over the contacts' normals", "[friction]") {
  Contact corner[3] = {floor_contact(0.5, 5000.0, Vector3d::Zero()), floor_contact(0.5, 5000.0, Vector3d::Zero()),
                       floor_contact(0.5, 5000.0, Vector3d::Zero())};
  corner[0].normal_world = Vector3d::UnitX();
  corner[1].normal_world = Vector3d::UnitY();
  corner[2].normal_world = Vector3d::UnitZ();
  double f[3];
  SurfaceFriction::normal_forces(corner, Vector3d(1.0, 2.0, -3.0), f);
  CHECK(f[0] == Approx(1.0));
  CHECK(f[1] == Approx(2.0));
  CHECK(f[2] == 0.0);  // pulling on that face: no normal force
  // A wedge, normals 11 degrees either side of y, 1 N on each.
  const double a = 11.0 * std::numbers::pi / 180.0;
  Contact wedge[2] = {floor_contact(0.5, 5000.0, Vector3d::Zero()), floor_contact(0.5, 5000.0, Vector3d::Zero())};
  wedge[0].normal_world = Vector3d(std::sin(a), std::cos(a), 0.0);
  wedge[1].normal_world = Vector3d(-std::sin(a), std::cos(a), 0.0);
  wedge[1].object = 1;
  SurfaceFriction::normal_forces(wedge, wedge[0].normal_world + wedge[1].normal_world, f);
  CHECK(f[0] == Approx(1.0));
  CHECK(f[1] == Approx(1.0));
  // Sliding along the wedge's edge (z): mu (1 N + 1 N) in all.
  SurfaceFriction friction(phantom_like());
  const Vector3d push = wedge[0].normal_world + wedge[1].normal_world;
  (void)friction.update(Vector3d::Zero(), wedge, push);
  CHECK(friction.update(Vector3d(0.0, 0.0, 0.01), wedge, push).z() == Approx(-0.5 * 2.0));
}

TEST_CASE("several contacts on one object share one stick point and one Coulomb limit", "[friction]") {
  SurfaceFriction friction(phantom_like());
  // Two contacts of object 0 with the same normal (a seam): counted once.
  const Contact seam[] = {floor_contact(0.5, 5000.0, Vector3d::Zero()), floor_contact(0.5, 5000.0, Vector3d::Zero())};
  const Vector3d push(0.0, 5.0, 0.0);
  (void)friction.update(Vector3d::Zero(), seam, push);
  CHECK(friction.update(Vector3d(1e-4, 0.0, 0.0), seam, push).x() == Approx(-800.0 * 1e-4));
  CHECK(friction.update(Vector3d(0.02, 0.0, 0.0), seam, push).x() == Approx(-0.5 * 5.0));
  // A crease of one object (normals x and y): it can only slide along z, so
  // an offset along x gives no friction and one along z does.
  SurfaceFriction crease_friction(phantom_like());
  Contact crease[2] = {floor_contact(0.5, 5000.0, Vector3d::Zero()), floor_contact(0.5, 5000.0, Vector3d::Zero())};
  crease[0].normal_world = Vector3d::UnitX();
  const Vector3d into(1.0, 1.0, 0.0);
  (void)crease_friction.update(Vector3d::Zero(), crease, into);
  const Vector3d f = crease_friction.update(Vector3d(-1e-4, 0.0, 2e-4), crease, into);
  CHECK(f.x() == Approx(0.0).margin(1e-12));
  CHECK(f.y() == Approx(0.0).margin(1e-12));
  CHECK(f.z() == Approx(-800.0 * 2e-4));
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
  CHECK(f.x() == Approx(-(800.0 + 400.0) * 1e-4));
  // Object 1 leaves for a tick, then comes back: its stick point is new
  // (where the HIP is), object 0's is still at x = 0.
  (void)friction.update(Vector3d(1e-4, 0.0, 0.0), std::span<const Contact>(two, 1), push);
  CHECK(friction.update(Vector3d(2e-4, 0.0, 0.0), two, push).x() == Approx(-800.0 * 2e-4));

  test::AllocationScope scope;
  for (int i = 0; i < 100; ++i) (void)friction.update(Vector3d(1e-6 * i, 0.0, 0.0), two, push);
  CHECK(scope.allocations() == 0);
}

TEST_CASE("sliding on a floor: friction opposes the motion with mu times the normal force", "[friction][end_to_end]") {
  for (const double mu : {0.5, 0.0}) {
    const std::vector<std::string> overrides = {"objects.0.material.friction=" + std::to_string(mu)};
    const Scene scene = load_scene(test::source_dir() / "tests/fixtures/scenes/friction/slide.json", overrides);
    auto engine = build_engine(scene, test::registry());
    Simulator sim(*engine);
    const Recorder& rec = sim.record(2100);
    RunOptions options;
    options.duration_s = scene.duration_s;
    const RunReport report = sim.run(options);
    REQUIRE(report.stop_reason.empty());
    const auto t = rec.series("time_s"), x = rec.series("x_m"), e = rec.series("penetration_m");
    const auto fx = rec.series("fx_cmd_N"), fy = rec.series("fy_cmd_N");
    int checked = 0;
    for (std::size_t i = 1; i < t.size(); ++i) {
      // Sliding: the stick point trails by mu K e / k_t = 3.1 mm, so it takes
      // up to 6.2 mm past a reversal (x = +-10 mm at t = 0.5, 1.5 s), or
      // 3.1 mm from the start, to slide: near the middle, after 0.15 s.
      if (std::abs(x[i]) > 3e-3 || t[i] < 0.15) continue;
      INFO("mu " << mu << ", t " << t[i] << " s, x " << x[i] * 1e3 << " mm");
      CHECK(fy[i] == Approx(5000.0 * e[i]).margin(1e-9));  // `none`: K e, friction adds nothing normal
      const double v = x[i] - x[i - 1];
      if (v == 0.0) continue;  // the encoder count did not change this tick
      // Coulomb: mu K e against the motion.
      const double expected = -std::copysign(mu * 5000.0 * e[i], v);
      CHECK(fx[i] == Approx(expected).margin(1e-9));
      ++checked;
    }
    CHECK(checked > 200);

  }
}

TEST_CASE("reset replays a run with friction exactly: the stick points are state", "[friction][end_to_end]") {
  const Scene scene = load_scene(test::source_dir() / "tests/fixtures/scenes/friction/slide.json");
  auto engine = build_engine(scene, test::registry());
  engine->start();
  const auto slide = [&] {
    std::vector<double> fx;
    for (int i = 0; i < 1500; ++i) {
      REQUIRE(engine->tick(1e-3));
      fx.push_back(engine->last().commanded_force_N.x());
      engine->device().simulation()->advance(1e-3);
    }
    return fx;
  };
  const auto first = slide();
  engine->reset(scene.seed);
  const auto second = slide();
  CHECK(first == second);
  CHECK(*std::min_element(first.begin(), first.end()) < -2.0);  // it did slide with friction
  engine->stop();
}

TEST_CASE("a hand held against friction sticks without a limit cycle", "[friction][end_to_end]") {
  const Scene scene = load_scene(test::source_dir() / "tests/fixtures/scenes/friction/hold.json");
  auto engine = build_engine(scene, test::registry());
  const double q = engine->device().info().encoder_resolution_m;
  Simulator sim(*engine);
  const Recorder& rec = sim.record(2600);
  RunOptions options;
  options.duration_s = scene.duration_s;
  REQUIRE(sim.run(options).stop_reason.empty());
  const auto t = rec.series("time_s"), x = rec.series("x_m"), fx = rec.series("fx_cmd_N");
  const auto fy = rec.series("fy_cmd_N"), contact = rec.series("contact");
  double x_lo = INFINITY, x_hi = -INFINITY, fx_lo = INFINITY, fx_hi = -INFINITY;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < scene.duration_s - 1.0) continue;  // the last second of the hold
    REQUIRE(contact[i] == 1.0);
    x_lo = std::min(x_lo, x[i]), x_hi = std::max(x_hi, x[i]);
    fx_lo = std::min(fx_lo, fx[i]), fx_hi = std::max(fx_hi, fx[i]);
    CHECK(std::abs(fx[i]) <= 1.0 * fy[i] + 1e-12);  // inside the Coulomb cone
  }
  INFO("x " << x_lo * 1e3 << " .. " << x_hi * 1e3 << " mm, fx " << fx_lo << " .. " << fx_hi << " N");
  CHECK(x_hi - x_lo <= 2.0 * q + 1e-12);  // quantization dither only: no tangential buzz
  CHECK(x_lo > 0.0);                      // it moved with the hand ...
  CHECK(fx_lo < -0.05);                   // ... and friction holds it against the hand's pull
}
