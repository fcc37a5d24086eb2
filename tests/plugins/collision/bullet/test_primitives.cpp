// Penetration depth and normal of the god object against analytic values.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "bullet_test_util.hpp"

using namespace haptic;
using haptic::test::bullet::approach;
using haptic::test::bullet::make;

TEST_CASE("plane: depth and normal exact, proxy on the surface", "[bullet]") {
  SceneObject floor;
  floor.shape = ShapeType::plane;
  floor.position_m = {0, 0.01, 0};
  floor.normal = {0, 1, 0};
  floor.material.stiffness_N_per_m = 800;
  auto backend = make({floor});
  Contact c[3];
  // From above, straight down to 2 mm inside, then slide sideways.
  REQUIRE(approach(*backend, {0.0, 0.03, 0.0}, {0.0, 0.008, 0.0}, 50, c) == 1);
  CHECK(std::abs(c[0].depth_m - 0.002) < 1e-9);
  CHECK((c[0].normal_world - Eigen::Vector3d::UnitY()).norm() < 1e-12);
  CHECK(std::abs(c[0].point_world_m.y() - 0.01) < 1e-9);
  CHECK(c[0].object == 0);
  CHECK(c[0].material.stiffness_N_per_m == 800);
  const std::size_t n = backend->query({0.05, 0.007, 0.0}, c);
  REQUIRE(n == 1);
  CHECK(std::abs(c[0].depth_m - 0.003) < 1e-9);
  CHECK(std::abs(backend->proxy_position().x() - 0.05) < 1e-9);
  // Back out: no contact, proxy follows the HIP.
  CHECK(backend->query({0.05, 0.02, 0.0}, c) == 0);
  CHECK((backend->proxy_position() - Eigen::Vector3d(0.05, 0.02, 0.0)).norm() < 1e-12);
}

TEST_CASE("plane: tilted plane, depth along its normal", "[bullet]") {
  SceneObject wall;
  wall.shape = ShapeType::plane;
  wall.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  wall.normal = {0, 1, 0};
  auto backend = make({wall});
  const Eigen::Vector3d n = wall.orientation * Eigen::Vector3d::UnitY();
  Contact c[3];
  const Eigen::Vector3d target = -0.004 * n + 0.01 * n.unitOrthogonal();
  REQUIRE(approach(*backend, 0.02 * n, target, 40, c) == 1);
  CHECK(std::abs(c[0].depth_m - 0.004) < 1e-9);
  CHECK((c[0].normal_world - n).norm() < 1e-12);
}
