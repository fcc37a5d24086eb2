// Penetration depth and normal of the god object against analytic values,
// for every primitive, in rotated poses, with and without a probe radius.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "bullet_test_util.hpp"

using namespace haptic;
using haptic::test::bullet::approach;
using haptic::test::bullet::make;

namespace {

constexpr double kTol = 1e-9;  // m: the required accuracy of depth and normal

Eigen::Quaterniond tilt() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0.5).normalized()));
}

SceneObject sphere(const Eigen::Vector3d& c, double r) {
  SceneObject o;
  o.shape = ShapeType::sphere;
  o.position_m = c;
  o.radius_m = r;
  return o;
}

}  // namespace

TEST_CASE("plane: depth and normal exact, proxy on the surface", "[bullet]") {
  SceneObject floor;
  floor.shape = ShapeType::plane;
  floor.position_m = {0, 0.01, 0};
  floor.normal = {0, 1, 0};
  floor.material.stiffness_N_per_m = 800;
  auto backend = make({floor});
  Contact c[3];
  REQUIRE(approach(*backend, {0.0, 0.03, 0.0}, {0.0, 0.008, 0.0}, 50, c) == 1);
  CHECK(std::abs(c[0].depth_m - 0.002) < kTol);
  CHECK((c[0].normal_world - Eigen::Vector3d::UnitY()).norm() < 1e-12);
  CHECK(std::abs(c[0].point_world_m.y() - 0.01) < kTol);
  CHECK(c[0].object == 0);
  CHECK(c[0].material.stiffness_N_per_m == 800);
  // Slide: the proxy follows over the surface, depth along the normal.
  REQUIRE(backend->query({0.05, 0.007, 0.0}, c) == 1);
  CHECK(std::abs(c[0].depth_m - 0.003) < kTol);
  CHECK(std::abs(backend->proxy_position().x() - 0.05) < kTol);
  // set_material changes what the next contact carries.
  backend->set_material(0, Material{1234.0, 1.0, 0.0});
  REQUIRE(backend->query({0.05, 0.007, 0.0}, c) == 1);
  CHECK(c[0].material.stiffness_N_per_m == 1234.0);
  // Back out: no contact, proxy follows the HIP.
  CHECK(backend->query({0.05, 0.02, 0.0}, c) == 0);
  CHECK((backend->proxy_position() - Eigen::Vector3d(0.05, 0.02, 0.0)).norm() < 1e-12);
}

TEST_CASE("plane: tilted plane, depth along its normal; probe radius grows it", "[bullet]") {
  SceneObject wall;
  wall.shape = ShapeType::plane;
  wall.orientation = tilt();
  wall.normal = {0, 1, 0};
  const Eigen::Vector3d n = wall.orientation * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d target = -0.004 * n + 0.01 * n.unitOrthogonal();
  Contact c[3];
  auto point = make({wall});
  REQUIRE(approach(*point, 0.02 * n, target, 40, c) == 1);
  CHECK(std::abs(c[0].depth_m - 0.004) < kTol);
  CHECK((c[0].normal_world - n).norm() < kTol);
  auto ball = make({wall}, {{"probe_radius", "1.5 mm"}});
  REQUIRE(approach(*ball, 0.02 * n, target, 40, c) == 1);
  CHECK(std::abs(c[0].depth_m - 0.0055) < kTol);
}

TEST_CASE("sphere: depth = R - |h - c|, radial normal, while sliding", "[bullet]") {
  const Eigen::Vector3d center(0.01, -0.02, 0.03);
  const double R = 0.05;
  for (double probe : {0.0, 0.002}) {
    auto backend = make({sphere(center, R)}, {{"probe_radius", probe}});
    Contact c[3];
    const Eigen::Vector3d dir = Eigen::Vector3d(0.3, 1.0, -0.2).normalized();
    REQUIRE(approach(*backend, center + 0.08 * dir, center + (R + probe - 0.003) * dir, 50, c) == 1);
    // Slide over the surface at constant depth through 0.3 rad, 1 kHz ticks.
    const Eigen::Vector3d axis = dir.unitOrthogonal();
    for (int i = 1; i <= 300; ++i) {
      const Eigen::Vector3d d = Eigen::AngleAxisd(0.001 * i, axis) * dir;
      const Eigen::Vector3d h = center + (R + probe - 0.003 - 1e-6 * (i % 7)) * d;
      REQUIRE(backend->query(h, c) == 1);
      const double expected = R + probe - (h - center).norm();
      REQUIRE(std::abs(c[0].depth_m - expected) < kTol);
      REQUIRE((c[0].normal_world - (h - center).normalized()).norm() < kTol);
      REQUIRE(std::abs((c[0].point_world_m - center).norm() - (R + probe)) < kTol);
    }
  }
}

TEST_CASE("box: each face of a rotated box, depth and normal exact", "[bullet]") {
  SceneObject box;
  box.shape = ShapeType::box;
  box.position_m = {0.02, 0.01, -0.03};
  box.orientation = tilt();
  box.half_extents_m = {0.04, 0.025, 0.03};
  auto backend = make({box});
  const Eigen::Matrix3d R = box.orientation.toRotationMatrix();
  for (int face = 0; face < 6; ++face) {
    const int k = face / 2;
    const double s = face % 2 == 0 ? 1.0 : -1.0;
    Eigen::Vector3d local = Eigen::Vector3d::Zero();
    local[(k + 1) % 3] = 0.3 * box.half_extents_m[(k + 1) % 3];
    local[(k + 2) % 3] = -0.2 * box.half_extents_m[(k + 2) % 3];
    Eigen::Vector3d outside = local, inside = local;
    outside[k] = s * (box.half_extents_m[k] + 0.02);
    inside[k] = s * (box.half_extents_m[k] - 0.0025);
    backend->reset();
    Contact c[3];
    REQUIRE(approach(*backend, box.position_m + R * outside, box.position_m + R * inside, 30, c) == 1);
    CHECK(std::abs(c[0].depth_m - 0.0025) < kTol);
    CHECK((c[0].normal_world - s * R.col(k)).norm() < kTol);
  }
}

TEST_CASE("box: a probe radius rounds edges; depth = r - distance to the core", "[bullet]") {
  SceneObject box;
  box.shape = ShapeType::box;
  box.half_extents_m = {0.02, 0.02, 0.02};
  const double r = 0.003;
  auto backend = make({box}, {{"probe_radius", r}});
  Contact c[3];
  // Toward the edge x = y = 0.02 along the diagonal.
  const Eigen::Vector3d diag = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d edge(0.02, 0.02, 0.0);
  REQUIRE(approach(*backend, edge + 0.02 * diag, edge + 0.001 * diag, 40, c) == 1);
  CHECK(std::abs(c[0].depth_m - (r - 0.001)) < kTol);
  CHECK((c[0].normal_world - diag).norm() < kTol);
}

TEST_CASE("cylinder: side of an infinite and of a finite cylinder, and a cap", "[bullet]") {
  SceneObject cyl;
  cyl.shape = ShapeType::cylinder;
  cyl.position_m = {0.0, 0.0, -0.01};
  cyl.orientation = tilt();
  cyl.radius_m = 0.065;
  const Eigen::Matrix3d R = cyl.orientation.toRotationMatrix();
  const Eigen::Vector3d axis = R.col(1), radial = R.col(0);
  for (double length : {std::numeric_limits<double>::infinity(), 0.2}) {
    cyl.length_m = length;
    auto backend = make({cyl});
    Contact c[3];
    // Slide along the axis and around it at 2 mm depth.
    REQUIRE(approach(*backend, cyl.position_m + 0.1 * radial, cyl.position_m + 0.063 * radial, 40, c) == 1);
    for (int i = 1; i <= 200; ++i) {
      const Eigen::Vector3d dir = Eigen::AngleAxisd(0.001 * i, axis) * radial;
      const Eigen::Vector3d h = cyl.position_m + (0.063 - 1e-6 * (i % 5)) * dir + 0.0002 * i * axis;
      REQUIRE(backend->query(h, c) == 1);
      REQUIRE(std::abs(c[0].depth_m - (0.002 + 1e-6 * (i % 5))) < kTol);
      REQUIRE((c[0].normal_world - dir).norm() < kTol);
    }
  }
  // Cap of the finite one: depth along the axis.
  cyl.length_m = 0.2;
  auto backend = make({cyl});
  Contact c[3];
  REQUIRE(approach(*backend, cyl.position_m + 0.15 * axis + 0.01 * radial,
                   cyl.position_m + 0.098 * axis + 0.01 * radial, 40, c) == 1);
  CHECK(std::abs(c[0].depth_m - 0.002) < kTol);
  CHECK((c[0].normal_world - axis).norm() < kTol);
}

TEST_CASE("capsule: side and end cap exact", "[bullet]") {
  SceneObject cap;
  cap.shape = ShapeType::capsule;
  cap.position_m = {0.01, 0.0, 0.0};
  cap.orientation = tilt();
  cap.radius_m = 0.01;
  cap.length_m = 0.06;
  const Eigen::Matrix3d R = cap.orientation.toRotationMatrix();
  const Eigen::Vector3d axis = R.col(1), radial = R.col(2);
  for (double probe : {0.0, 0.001}) {
    const double rho = 0.01 + probe;
    auto backend = make({cap}, {{"probe_radius", probe}});
    Contact c[3];
    // Side, 1.5 mm deep at 1 cm along the axis.
    const Eigen::Vector3d base = cap.position_m + 0.01 * axis;
    REQUIRE(approach(*backend, base + 0.03 * radial, base + (rho - 0.0015) * radial, 40, c) == 1);
    CHECK(std::abs(c[0].depth_m - 0.0015) < kTol);
    CHECK((c[0].normal_world - radial).norm() < kTol);
    // End cap: around the end sphere.
    backend->reset();
    const Eigen::Vector3d end = cap.position_m + 0.03 * axis;
    const Eigen::Vector3d d = (axis + 0.5 * radial).normalized();
    REQUIRE(approach(*backend, end + 0.03 * d, end + (rho - 0.002) * d, 40, c) == 1);
    CHECK(std::abs(c[0].depth_m - 0.002) < kTol);
    CHECK((c[0].normal_world - d).norm() < kTol);
  }
}

TEST_CASE("convex hull: faces from Bullet's hull computer, depth exact", "[bullet]") {
  SceneObject hull;
  hull.shape = ShapeType::convex_hull;
  hull.position_m = {0.0, 0.01, 0.0};
  // A cube of side 4 cm with an interior point (dropped by the hull).
  for (int i = 0; i < 8; ++i)
    hull.points_m.emplace_back(i & 1 ? 0.02 : -0.02, i & 2 ? 0.02 : -0.02, i & 4 ? 0.02 : -0.02);
  hull.points_m.emplace_back(0.001, 0.002, 0.0);
  auto backend = make({hull});
  Contact c[3];
  REQUIRE(approach(*backend, {0.005, 0.05, 0.003}, {0.005, 0.027, 0.003}, 40, c) == 1);
  CHECK(std::abs(c[0].depth_m - 0.003) < kTol);
  CHECK((c[0].normal_world - Eigen::Vector3d::UnitY()).norm() < kTol);
}

TEST_CASE("corner: three planes give three simultaneous contacts", "[bullet]") {
  std::vector<SceneObject> walls(3);
  for (int i = 0; i < 3; ++i) {
    walls[i].shape = ShapeType::plane;
    walls[i].normal = Eigen::Vector3d::Unit(i);
    walls[i].material.stiffness_N_per_m = 100.0 * (i + 1);
  }
  auto backend = make(walls);
  REQUIRE(backend->capacity() >= 3);
  Contact c[3];
  const Eigen::Vector3d h(-0.001, -0.002, -0.003);
  REQUIRE(approach(*backend, {0.01, 0.01, 0.01}, h, 40, c) == 3);
  for (int i = 0; i < 3; ++i) {
    const Contact& k = c[i];
    REQUIRE(k.object >= 0);
    CHECK(std::abs(k.depth_m + h[k.object]) < kTol);
    CHECK((k.normal_world - Eigen::Vector3d::Unit(k.object)).norm() < 1e-12);
    CHECK(k.material.stiffness_N_per_m == 100.0 * (k.object + 1));
  }
  CHECK(backend->proxy_position().norm() < 1e-8);
}

TEST_CASE("friction leaves the proxy frictionless: the core renders it", "[bullet]") {
  // The engine's SurfaceFriction renders mu (tests/engine/core/test_surface_friction.cpp);
  // the proxy stays at the point nearest the HIP, so depth and normal are
  // those of a frictionless contact even with mu = 0.5.
  SceneObject floor;
  floor.shape = ShapeType::plane;
  floor.material = Material{1000.0, 0.0, 0.5};
  auto b = make({floor});
  Contact c[3];
  REQUIRE(approach(*b, {0.0, 0.01, 0.0}, {0.0, -0.002, 0.0}, 40, c) == 1);
  REQUIRE(b->query({0.0005, -0.002, 0.0}, c) == 1);
  CHECK(std::abs(b->proxy_position().x() - 0.0005) < 1e-9);
  CHECK(std::abs(c[0].point_world_m.x() - 0.0005) < 1e-9);
  CHECK(std::abs(c[0].depth_m - 0.002) < 1e-9);
  CHECK(c[0].material.friction == 0.5);  // handed on with the contact
  // On a sphere the contact follows the HIP's radial direction.
  SceneObject ball;
  ball.shape = ShapeType::sphere;
  ball.radius_m = 0.05;
  ball.material = Material{1000.0, 0.0, 0.5};
  auto s = make({ball});
  REQUIRE(approach(*s, {0.0, 0.07, 0.0}, {0.0, 0.048, 0.0}, 40, c) == 1);
  const double a = 0.0005 / 0.048;
  const Eigen::Vector3d h = 0.048 * Eigen::Vector3d(std::sin(a), std::cos(a), 0.0);
  REQUIRE(s->query(h, c) == 1);
  CHECK((c[0].normal_world - h.normalized()).norm() < 1e-9);
  CHECK(std::abs(c[0].depth_m - 0.002) < 1e-9);
}
