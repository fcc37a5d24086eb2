// The sphere probe's separating planes against brute force: a plane taken at
// x bounds the distance to its triangle from below everywhere (random
// points, along random segments), equals it at x, and an unknown plane
// never rejects.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "bullet_test_util.hpp"
#include "separating_planes.hpp"

using namespace haptic;
using haptic::plugins::bullet::SeparatingPlanes;
using haptic::test::bullet::triangle_distance;

namespace {

struct Tri {
  Eigen::Vector3d a, b, c;
};

// Random triangles of 0.1-3 mm near the origin, some of them slivers (as at
// a UV sphere's poles).
Tri random_triangle(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d centre(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng));
  const double size = 1e-4 + 3e-3 * (0.5 + 0.5 * u(rng));
  const Eigen::Vector3d e1 = size * Eigen::Vector3d(u(rng), u(rng), u(rng));
  Eigen::Vector3d e2 = size * Eigen::Vector3d(u(rng), u(rng), u(rng));
  if (u(rng) > 0.5) e2 = 0.999 * e1 + 0.02 * e2;  // a sliver
  return {centre, centre + e1, centre + e2};
}

// A point within a few mm of the triangle, on any side (face, edge and
// corner regions alike).
Eigen::Vector3d random_near(std::mt19937_64& rng, const Tri& t) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return (t.a + t.b + t.c) / 3.0 + 4e-3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
}

}  // namespace

TEST_CASE("separating planes: an unknown plane never rejects", "[bullet]") {
  SeparatingPlanes p;
  CHECK(p.empty());
  p.reset(3);
  CHECK_FALSE(p.empty());
  const Eigen::Vector3d x(0.01, -0.02, 0.3), u(1e-3, 2e-3, -1e-3);
  CHECK(p.point_bound(1, x) == -std::numeric_limits<double>::infinity());
  CHECK(p.segment_bound(2, x, u, 1.0) == -std::numeric_limits<double>::infinity());
}

TEST_CASE("separating planes: a lower bound of the distance everywhere, exact where taken", "[bullet]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SeparatingPlanes p;
  p.reset(1);
  for (int trial = 0; trial < 200; ++trial) {
    const Tri t = random_triangle(rng);
    const Eigen::Vector3d x = random_near(rng, t);
    Eigen::Vector3d c;
    const double d = triangle_distance(x, t.a, t.b, t.c, c);
    p.refresh(0, x, c, d, t.a, t.b - t.a, t.c - t.a);
    // Tight at x: the plane through the nearest point, normal to x - c.
    REQUIRE(std::abs(p.point_bound(0, x) - d) < 1e-15);
    // A lower bound at every other point, and along segments (least at an end).
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d y = random_near(rng, t);
      Eigen::Vector3d q;
      REQUIRE(p.point_bound(0, y) <= triangle_distance(y, t.a, t.b, t.c, q) + 1e-15);
      const Eigen::Vector3d u = random_near(rng, t) - y;
      const double t_end = unit(rng);
      const double sb = p.segment_bound(0, y, u, t_end);
      REQUIRE(std::abs(sb - std::min(p.point_bound(0, y), p.point_bound(0, y + t_end * u))) < 1e-15);
      for (int s = 0; s <= 20; ++s) {
        const Eigen::Vector3d z = y + (t_end * s / 20.0) * u;
        REQUIRE(sb <= triangle_distance(z, t.a, t.b, t.c, q) + 1e-15);
      }
    }
    // A point on the triangle gives no direction: the plane is kept.
    const Eigen::Vector4d before(p.point_bound(0, Eigen::Vector3d::UnitX()), p.point_bound(0, Eigen::Vector3d::UnitY()),
                                 p.point_bound(0, Eigen::Vector3d::UnitZ()), p.point_bound(0, Eigen::Vector3d::Zero()));
    p.refresh(0, t.a, t.a, 0.0, t.a, t.b - t.a, t.c - t.a);
    REQUIRE(p.point_bound(0, Eigen::Vector3d::UnitX()) == before[0]);
    REQUIRE(p.point_bound(0, Eigen::Vector3d::Zero()) == before[3]);
  }
}
