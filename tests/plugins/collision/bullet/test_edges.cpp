// Force continuity across edges, thin objects at speed, adjacent objects.
// "Force" is what a pure spring renderer would command: sum of k d n.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "bullet_test_util.hpp"

using namespace haptic;
using namespace haptic::test::bullet;

namespace {

constexpr double kRate = 1000.0;  // Hz, servo rate of the slides
constexpr double kK = 1000.0;     // N/m, stiffness of the objects

SceneObject box(const Eigen::Vector3d& center, const Eigen::Vector3d& half, double k = kK) {
  SceneObject o;
  o.shape = ShapeType::box;
  o.position_m = center;
  o.half_extents_m = half;
  o.material.stiffness_N_per_m = k;
  return o;
}

// Slides the HIP from a to b at `speed`; returns the force of every tick.
std::vector<Eigen::Vector3d> slide(CollisionBackend& b, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                   double speed, std::vector<int>* objects = nullptr,
                                   std::vector<Eigen::Vector3d>* proxies = nullptr) {
  const int ticks = int(std::ceil((to - from).norm() / speed * kRate));
  std::vector<Eigen::Vector3d> forces;
  Contact c[3];
  for (int i = 0; i <= ticks; ++i) {
    const std::size_t n = b.query(from + (to - from) * (double(i) / ticks), c);
    forces.push_back(spring_force(std::span<const Contact>(c, n)));
    if (objects) objects->push_back(n > 0 ? c[0].object : -1);
    if (proxies) proxies->push_back(b.proxy_position());
  }
  return forces;
}

double max_step(const std::vector<Eigen::Vector3d>& f, int* at = nullptr) {
  double worst = 0.0;
  for (std::size_t i = 1; i < f.size(); ++i)
    if ((f[i] - f[i - 1]).norm() > worst) {
      worst = (f[i] - f[i - 1]).norm();
      if (at) *at = int(i);
    }
  return worst;
}

}  // namespace

TEST_CASE("box edge, probe radius 2 mm: force steps <= 2 k v dt across the rounded edge", "[bullet]") {
  // Top face at y = 0.02, grown to 0.022; the HIP 1 mm inside slides off the
  // edge at x = 0.02 at 0.1 m/s. Over the rounding the force turns and fades
  // at a rate <= k v (1 + depth / distance to the edge) <= 2 k v.
  const double v = 0.1, r = 0.002;
  auto b = make({box({0, 0, 0}, {0.02, 0.02, 0.02})}, {{"probe_radius", r}});
  Contact c[3];
  approach(*b, {0.0, 0.05, 0.0}, {0.0, 0.021, 0.0}, 30, c);
  const auto f = slide(*b, {0.0, 0.021, 0.0}, {0.03, 0.021, 0.0}, v);
  const double bound = 2.0 * kK * v / kRate;  // 0.2 N
  CHECK((f.front() - Eigen::Vector3d(0, 1.0, 0)).norm() < 1e-9);
  CHECK(f.back().norm() == 0.0);
  CHECK(max_step(f) <= bound);
}

TEST_CASE("box edge, point probe: constant force, then one step of k d when the HIP leaves", "[bullet]") {
  // A sharp edge is a discontinuous surface: the force stays k d until the
  // HIP passes the side plane (it is then in free space) and drops once.
  // Any other step would be the proxy's fault.
  auto b = make({box({0, 0, 0}, {0.02, 0.02, 0.02})});
  Contact c[3];
  approach(*b, {0.0, 0.05, 0.0}, {0.0, 0.019, 0.0}, 30, c);
  const auto f = slide(*b, {0.0, 0.019, 0.0}, {0.03, 0.019, 0.0}, 0.1);
  int steps = 0;
  for (std::size_t i = 1; i < f.size(); ++i) {
    const double s = (f[i] - f[i - 1]).norm();
    if (s > 1e-9) {
      ++steps;
      CHECK(std::abs(s - kK * 0.001) < 1e-9);
    }
  }
  CHECK(steps == 1);
}

TEST_CASE("flat mesh: sliding across shared edges and vertices, force constant to 1e-9 N", "[bullet]") {
  auto b = make_mesh_backend(grid(0.1, 20), kK);  // 5 mm cells, 800 triangles
  Contact c[3];
  approach(*b, {-0.04, 0.02, -0.04}, {-0.04, -0.001, -0.04}, 30, c);
  // The diagonal runs through grid vertices and along cell diagonals.
  const auto f = slide(*b, {-0.04, -0.001, -0.04}, {0.04, -0.001, 0.04}, 0.1);
  for (const auto& x : f) REQUIRE((x - Eigen::Vector3d(0, 1.0, 0)).norm() < 1e-9);
  const auto g = slide(*b, {0.04, -0.001, 0.04}, {0.04, -0.001, -0.0375}, 0.1);  // along an edge line
  for (const auto& x : g) REQUIRE((x - Eigen::Vector3d(0, 1.0, 0)).norm() < 1e-9);
}

TEST_CASE("tessellated sphere: shared edges give steps <= k d theta + 2 k v dt", "[bullet]") {
  // 71 x 71 UV sphere (10,082 triangles), r = 5 cm; HIP 1 mm inside on a
  // circle of latitude 30 deg at 0.1 m/s. Facet normals differ by at most
  // theta = 2 pi / 71 between neighbours: that is the largest honest step.
  const int n = 71;
  auto b = make_mesh_backend(uv_sphere(0.05, n, n), kK);
  const double R = 0.049, lat = 30.0 * M_PI / 180.0, v = 0.1;
  auto at = [&](double phi) {
    return Eigen::Vector3d(R * std::cos(lat) * std::cos(phi), R * std::sin(lat), R * std::cos(lat) * std::sin(phi));
  };
  Contact c[3];
  approach(*b, at(0.0) * 1.5, at(0.0), 40, c);
  const int ticks = int(1.0 * R * std::cos(lat) / v * kRate);  // 1 rad of longitude
  std::vector<Eigen::Vector3d> f;
  for (int i = 0; i <= ticks; ++i) {
    const std::size_t k = b->query(at(double(i) / ticks), c);
    REQUIRE(k >= 1);
    REQUIRE(c[0].depth_m > 0.0005);
    REQUIRE(c[0].depth_m < 0.0011);
    f.push_back(spring_force(std::span<const Contact>(c, k)));
  }
  const double bound = kK * 0.001 * (2.0 * M_PI / n) + 2.0 * kK * v / kRate;
  CHECK(max_step(f) <= bound);
}

TEST_CASE("adjacent boxes (four walls): flush joint, no step, material switches at the joint", "[bullet]") {
  std::vector<SceneObject> walls{box({-0.02, 0, 0}, {0.02, 0.01, 0.02}, 500.0),
                                 box({0.02, 0, 0}, {0.02, 0.01, 0.02}, 2000.0)};
  auto b = make(walls);
  Contact c[3];
  approach(*b, {-0.03, 0.03, 0.0}, {-0.03, 0.009, 0.0}, 30, c);
  std::vector<int> objects;
  std::vector<Eigen::Vector3d> proxies;
  slide(*b, {-0.03, 0.009, 0.0}, {0.03, 0.009, 0.0}, 0.1, &objects, &proxies);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    REQUIRE(std::abs(proxies[i].y() - 0.01) < 1e-8);
    if (std::abs(proxies[i].x()) > 1e-9) REQUIRE(objects[i] == (proxies[i].x() < 0.0 ? 0 : 1));
  }
}

TEST_CASE("thin box 1 mm hit at 0.5 m/s: the proxy stays outside", "[bullet]") {
  auto b = make({box({0, -0.0005, 0}, {0.05, 0.0005, 0.05})});  // top y = 0, bottom y = -1 mm
  Contact c[3];
  const double v = 0.5;
  for (int i = 0; i <= 60; ++i) {  // 1 kHz: 0.5 mm per tick, from +10 mm to -20 mm
    const Eigen::Vector3d h(0.001, 0.01 - v * i / kRate, 0.002);
    const std::size_t n = b->query(h, c);
    REQUIRE(b->proxy_position().y() >= -1e-12);
    if (h.y() < 0.0) {
      REQUIRE(n == 1);
      REQUIRE((c[0].normal_world - Eigen::Vector3d::UnitY()).norm() < 1e-12);
      REQUIRE(std::abs(c[0].depth_m + h.y()) < 1e-9);
    }
  }
  // One tick from 1 mm above to 5 mm below, and a thin mesh sheet from below.
  b->reset();
  b->query({0.0, 0.001, 0.0}, c);
  REQUIRE(b->query({0.0, -0.005, 0.0}, c) == 1);
  CHECK(b->proxy_position().y() >= 0.0);
  auto sheet = make_mesh_backend(grid(0.1, 4), kK);
  for (int i = 0; i <= 40; ++i) sheet->query({0.003, -0.01 + v * i / kRate, 0.0}, c);
  CHECK(sheet->proxy_position().y() < 0.0);
  REQUIRE(sheet->query({0.003, 0.01, 0.0}, c) == 1);
  CHECK((c[0].normal_world + Eigen::Vector3d::UnitY()).norm() < 1e-12);
}

TEST_CASE("thin round objects: a HIP through a 2 mm sphere's centre does not flip the proxy", "[bullet]") {
  SceneObject s;
  s.shape = ShapeType::sphere;
  s.radius_m = 0.002;
  auto b = make({s});
  Contact c[3];
  for (int i = 0; i <= 30; ++i) {
    b->query({0.0, 0.005 - 0.5 * i / kRate, 0.0}, c);  // down to -10 mm
    REQUIRE(b->proxy_position().y() > 0.0);
  }
}
