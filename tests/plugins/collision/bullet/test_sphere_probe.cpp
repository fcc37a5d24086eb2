// A sphere probe (probe_radius > 0) on triangle meshes, convex hulls and
// finite cylinders: every object is grown by the radius (the set of points
// within r of it). Depth and normal against analytic values in the face,
// edge and corner (rim) regions, thin objects at speed, shared mesh edges,
// the closed-mesh reset and the mesh trees.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "bullet_test_util.hpp"
#include "test_paths.hpp"

using namespace haptic;
using namespace haptic::test::bullet;

namespace {

constexpr double kTol = 1e-9;  // m: required accuracy of depth and normal
constexpr double kRate = 1000.0;
constexpr double kK = 1000.0;

Eigen::Quaterniond tilt() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0.5).normalized()));
}

// The analytic grown box: for a HIP outside the core box |x_i| <= e_i (object
// frame l), depth = r - |max(|l| - e, 0)|, normal along that offset.
struct RoundedBox {
  Eigen::Matrix3d R;
  Eigen::Vector3d center, e;
  double r;
  Eigen::Vector3d world(const Eigen::Vector3d& l) const { return center + R * l; }
  void expect(const Eigen::Vector3d& hip, double& depth, Eigen::Vector3d& normal) const {
    const Eigen::Vector3d l = R.transpose() * (hip - center);
    Eigen::Vector3d q;
    for (int i = 0; i < 3; ++i) q[i] = std::copysign(std::max(std::abs(l[i]) - e[i], 0.0), l[i]);
    depth = r - q.norm();
    normal = R * q.normalized();
  }
};

// The analytic grown finite cylinder (radius Rc, half length h, axis y).
struct RoundedCylinder {
  Eigen::Matrix3d R;
  Eigen::Vector3d center;
  double Rc, h, r;
  void expect(const Eigen::Vector3d& hip, double& depth, Eigen::Vector3d& normal) const {
    const Eigen::Vector3d l = R.transpose() * (hip - center);
    const double rho = std::hypot(l.x(), l.z());
    const double dr = std::max(rho - Rc, 0.0), dy = std::copysign(std::max(std::abs(l.y()) - h, 0.0), l.y());
    const Eigen::Vector3d radial(l.x() / rho, 0.0, l.z() / rho);
    const Eigen::Vector3d q = dr * radial + dy * Eigen::Vector3d::UnitY();
    depth = r - q.norm();
    normal = R * q.normalized();
  }
};

// Drives the HIP along `path` (first point approached from `outside`) and
// checks every tick against the oracle.
template <class Oracle>
void check_path(CollisionBackend& b, const Oracle& oracle, const Eigen::Vector3d& outside,
                const std::vector<Eigen::Vector3d>& path, double tol = kTol) {
  Contact c[3];
  b.reset();
  approach(b, outside, path.front(), 40, c);
  for (const auto& h : path) {
    double depth;
    Eigen::Vector3d normal;
    oracle.expect(h, depth, normal);
    REQUIRE(depth > 0.0);
    REQUIRE(b.query(h, c) == 1);
    INFO("hip " << h.transpose() << " depth " << c[0].depth_m << " expected " << depth << " normal "
                << c[0].normal_world.transpose() << " expected " << normal.transpose());
    REQUIRE(std::abs(c[0].depth_m - depth) < tol);
    REQUIRE((c[0].normal_world - normal).norm() < tol);
  }
}

// HIP paths at distance `dist` from the core: over an edge of the box (from
// the top face over the rounding onto the side face), and over a corner.
std::vector<Eigen::Vector3d> edge_arc(const RoundedBox& box, double dist) {
  std::vector<Eigen::Vector3d> p;
  const Eigen::Vector3d edge(box.e.x(), box.e.y(), 0.3 * box.e.z());
  for (int i = 0; i <= 300; ++i) {
    const double phi = (110.0 - 130.0 * i / 300.0) * M_PI / 180.0;  // 110 deg .. -20 deg
    Eigen::Vector3d l = edge + dist * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
    if (phi > M_PI / 2) l = edge + Eigen::Vector3d(dist * std::cos(phi), dist, 0.0);  // over the top face
    if (phi < 0.0) l = edge + Eigen::Vector3d(dist, dist * std::sin(phi), 0.0);       // over the side face
    p.push_back(box.world(l));
  }
  return p;
}

std::vector<Eigen::Vector3d> corner_arc(const RoundedBox& box, double dist) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= 200; ++i) {
    const double a = (0.15 + 0.7 * i / 200.0) * M_PI / 2, b = (0.2 + 0.1 * std::sin(0.05 * i)) * M_PI;
    const Eigen::Vector3d d(std::cos(a) * std::sin(b), std::cos(b), std::sin(a) * std::sin(b));
    p.push_back(box.world(box.e + dist * d));
  }
  return p;
}

std::unique_ptr<plugins::bullet::GodObjectBackend> hull_backend(const RoundedBox& box, double r) {
  SceneObject o;
  o.shape = ShapeType::convex_hull;
  o.position_m = box.center;
  o.orientation = tilt();
  for (int i = 0; i < 8; ++i)
    o.points_m.emplace_back(i & 1 ? box.e.x() : -box.e.x(), i & 2 ? box.e.y() : -box.e.y(),
                            i & 4 ? box.e.z() : -box.e.z());
  o.points_m.emplace_back(0.1 * box.e.x(), 0.0, -0.2 * box.e.z());  // inside, dropped by the hull
  return make({o}, {{"probe_radius", r}});
}

RoundedBox tilted_box(double r) {
  return RoundedBox{tilt().toRotationMatrix(), Eigen::Vector3d(0.01, -0.02, 0.005), Eigen::Vector3d(0.02, 0.015, 0.025),
                    r};
}

double mesh_distance(const plugins::bullet::MeshData& m, const Eigen::Vector3d& x, Eigen::Vector3d& nearest) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    if ((b - a).cross(c - a).norm() < 1e-14) continue;
    Eigen::Vector3d q;
    const double d = triangle_distance(x, a, b, c, q);
    if (d < best) {
      best = d;
      nearest = q;
    }
  }
  return best;
}

std::vector<Eigen::Vector3d> slide_forces(CollisionBackend& b, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                          double speed) {
  const int ticks = int(std::ceil((to - from).norm() / speed * kRate));
  std::vector<Eigen::Vector3d> f;
  Contact c[3];
  for (int i = 0; i <= ticks; ++i) {
    const std::size_t n = b.query(from + (to - from) * (double(i) / ticks), c);
    f.push_back(spring_force(std::span<const Contact>(c, n)));
  }
  return f;
}

double max_step(const std::vector<Eigen::Vector3d>& f) {
  double worst = 0.0;
  for (std::size_t i = 1; i < f.size(); ++i) worst = std::max(worst, (f[i] - f[i - 1]).norm());
  return worst;
}

}  // namespace

TEST_CASE("sphere probe, mesh: face, edge and corner of a tilted box mesh, exact", "[bullet]") {
  const double r = 0.002;
  const RoundedBox box = tilted_box(r);
  for (bool bullet_tree : {false, true}) {
    auto b = make_mesh_backend(box_mesh(box.e), kK, bullet_tree, r, plugins::bullet::Pose(tilt(), box.center));
    // Face: 1.2 mm under the grown top face, sliding across its two triangles.
    std::vector<Eigen::Vector3d> face;
    for (int i = 0; i <= 300; ++i)
      face.push_back(box.world({-0.015 + 0.0001 * i, box.e.y() + r - 0.0012, -0.01 + 0.00007 * i}));
    check_path(*b, box, box.world({-0.015, box.e.y() + 0.02, -0.01}), face);
    // Over the rounded edge, 0.8 mm from the core (depth 1.2 mm), and a corner.
    const auto edge = edge_arc(box, 0.0008);
    check_path(*b, box, box.world({0.0, box.e.y() + 0.02, 0.3 * box.e.z()}), edge);
    const auto corner = corner_arc(box, 0.0007);
    check_path(*b, box, box.world(box.e * 1.5), corner);
  }
}

TEST_CASE("sphere probe, convex hull: face, edge and corner, exact", "[bullet]") {
  const double r = 0.002;
  const RoundedBox box = tilted_box(r);
  auto b = hull_backend(box, r);
  std::vector<Eigen::Vector3d> face;
  for (int i = 0; i <= 300; ++i)
    face.push_back(box.world({-0.015 + 0.0001 * i, box.e.y() + r - 0.0015, -0.01 + 0.00007 * i}));
  check_path(*b, box, box.world({-0.015, box.e.y() + 0.02, -0.01}), face);
  check_path(*b, box, box.world({0.0, box.e.y() + 0.02, 0.3 * box.e.z()}), edge_arc(box, 0.0011));
  check_path(*b, box, box.world(box.e * 1.5), corner_arc(box, 0.0005));
}

TEST_CASE("sphere probe, finite cylinder: side, cap and the rim torus, exact", "[bullet]") {
  const double r = 0.002;
  SceneObject o;
  o.shape = ShapeType::cylinder;
  o.position_m = {0.01, 0.0, -0.02};
  o.orientation = tilt();
  o.radius_m = 0.02;
  o.length_m = 0.06;
  const RoundedCylinder cyl{tilt().toRotationMatrix(), o.position_m, 0.02, 0.03, r};
  auto b = make({o}, {{"probe_radius", r}});
  auto world = [&](double rho, double phi, double y) {
    return Eigen::Vector3d(cyl.center + cyl.R * Eigen::Vector3d(rho * std::cos(phi), y, rho * std::sin(phi)));
  };
  // Side, sliding around and along; cap, sliding across.
  std::vector<Eigen::Vector3d> side, cap, rim;
  for (int i = 0; i <= 300; ++i) side.push_back(world(0.02 + r - 0.0013, 0.3 + 0.001 * i, -0.01 + 0.0001 * i));
  check_path(*b, cyl, world(0.04, 0.3, -0.01), side);
  for (int i = 0; i <= 300; ++i) cap.push_back(world(0.015 - 0.0001 * i, 1.0 + 0.002 * i, 0.03 + r - 0.0009));
  check_path(*b, cyl, world(0.015, 1.0, 0.05), cap);
  // Over the rim, 0.9 mm from the rim circle, from the side (-20 deg) over
  // the torus to the cap (110 deg), turning around the axis as well.
  for (int i = 0; i <= 300; ++i) {
    const double a = (-20.0 + 130.0 * i / 300.0) * M_PI / 180.0, d = 0.0009;
    double rho = 0.02 + d * std::cos(a), y = 0.03 + d * std::sin(a);
    if (a < 0.0) rho = 0.02 + d;
    if (a > M_PI / 2) y = 0.03 + d;
    rim.push_back(world(rho, 2.0 + 0.0005 * i, y));
  }
  check_path(*b, cyl, world(0.035, 2.0, 0.0), rim);
  // Straight at the rim along the bisector: one exact entry on the torus.
  b->reset();
  Contact c[3];
  const Eigen::Vector3d dir = cyl.R * Eigen::Vector3d(std::cos(2.5), 1.0, std::sin(2.5)).normalized();
  const Eigen::Vector3d rim_point = world(0.02, 2.5, 0.03);
  REQUIRE(approach(*b, rim_point + 0.02 * dir, rim_point + 0.0004 * dir, 30, c) == 1);
  CHECK(std::abs(c[0].depth_m - (r - 0.0004)) < kTol);
  CHECK((c[0].normal_world - dir).norm() < kTol);
}

TEST_CASE("sphere probe: thin sheet and thin hull hit at 0.5 m/s, the proxy stays outside", "[bullet]") {
  const double r = 0.001, v = 0.5;
  // A mesh sheet y = 0 (open) and a 1 mm hull slab -1 mm <= y <= 0: both
  // grown surfaces are at y = r.
  SceneObject slab;
  slab.shape = ShapeType::convex_hull;
  for (int i = 0; i < 8; ++i) slab.points_m.emplace_back(i & 1 ? 0.05 : -0.05, i & 2 ? 0.0 : -0.001, i & 4 ? 0.05 : -0.05);
  std::unique_ptr<plugins::bullet::GodObjectBackend> backends[] = {make_mesh_backend(grid(0.1, 4), kK, false, r),
                                                                   make({slab}, {{"probe_radius", r}})};
  for (auto& b : backends) {
    Contact c[3];
    for (int i = 0; i <= 60; ++i) {  // 0.5 mm per tick, from +10 mm to -20 mm
      const Eigen::Vector3d h(0.001, 0.01 - v * i / kRate, 0.002);
      const std::size_t n = b->query(h, c);
      REQUIRE(b->proxy_position().y() >= r - 1e-12);
      if (h.y() < r) {
        REQUIRE(n == 1);
        REQUIRE((c[0].normal_world - Eigen::Vector3d::UnitY()).norm() < 1e-12);
        REQUIRE(std::abs(c[0].depth_m - (r - h.y())) < kTol);
      }
    }
    // One tick from 2 mm above to 5 mm below.
    b->reset();
    b->query({0.0, 0.003, 0.0}, c);
    REQUIRE(b->query({0.0, -0.005, 0.0}, c) == 1);
    CHECK(b->proxy_position().y() >= r - 1e-12);
    CHECK(std::abs(c[0].depth_m - (r + 0.005)) < kTol);
  }
}

TEST_CASE("sphere probe: sliding across shared mesh edges at 0.1 m/s", "[bullet]") {
  // Flat sheet: the offset faces of coplanar triangles and the edge
  // cylinders between them meet flush, so the force is constant to 1e-9 N
  // (1e-12 m of depth at 1 N/mm) across edges and vertices.
  const double r = 0.002;
  auto sheet = make_mesh_backend(grid(0.1, 20), kK, false, r);
  Contact c[3];
  approach(*sheet, {-0.04, 0.02, -0.04}, {-0.04, 0.001, -0.04}, 30, c);
  const Eigen::Vector3d expected(0, kK * (r - 0.001), 0);
  for (const auto& f : slide_forces(*sheet, {-0.04, 0.001, -0.04}, {0.04, 0.001, 0.04}, 0.1))
    REQUIRE((f - expected).norm() < 1e-9);
  for (const auto& f : slide_forces(*sheet, {0.04, 0.001, 0.04}, {0.04, 0.001, -0.0375}, 0.1))  // on an edge line
    REQUIRE((f - expected).norm() < 1e-9);
  // Tessellated sphere (71 x 71, r = 5 cm): the grown surface is smooth (C1),
  // so there is no facet step k d theta; over an edge cylinder the force
  // turns smoothly: steps <= 2 k v dt = 0.2 N (below). Depth and normal are exact against the brute-force
  // distance to all triangles: depth = r - dist(HIP, mesh). The HIP runs at
  // 1 mm outside the sphere, so dist >= 1 mm = r / 2 and the force turns at
  // most at |dF/dt| <= k v + k (r - dist) v / dist = k v r / dist <= 2 k v.
  const int n = 71;
  const auto mesh = uv_sphere(0.05, n, n);
  auto b = make_mesh_backend(mesh, kK, false, r);
  const double lat = 30.0 * M_PI / 180.0, v = 0.1;
  auto at = [&](double phi, double R) {
    return Eigen::Vector3d(R * std::cos(lat) * std::cos(phi), R * std::sin(lat), R * std::cos(lat) * std::sin(phi));
  };
  const double R = 0.051;
  approach(*b, at(0.0, 0.07), at(0.0, R), 40, c);
  const int ticks = int(0.5 * R * std::cos(lat) / v * kRate);  // 0.5 rad of longitude
  std::vector<Eigen::Vector3d> f;
  for (int i = 0; i <= ticks; ++i) {
    const Eigen::Vector3d h = at(0.5 * i / ticks, R);
    const std::size_t k = b->query(h, c);
    REQUIRE(k == 1);
    f.push_back(spring_force(std::span<const Contact>(c, k)));
    if (i % 5 == 0) {
      Eigen::Vector3d q;
      const double d = mesh_distance(mesh, h, q);
      REQUIRE(std::abs(c[0].depth_m - (r - d)) < kTol);
      REQUIRE((c[0].normal_world - (h - q).normalized()).norm() < 1e-8);
    }
  }
  CHECK(max_step(f) <= 2.0 * kK * v / kRate);
}

TEST_CASE("sphere probe: on the convex outside of the torus mesh, depth = r - dist(HIP, mesh)", "[bullet]") {
  // Torus R = 4 cm, tube 1.5 cm (2,304 triangles). Where the surface is
  // convex (outside, |v| < 50 deg around the tube) the grown mesh is smooth
  // and the proxy sits at the nearest point: one contact, depth exactly
  // r - dist(HIP, mesh) (brute force over all triangles), normal from the
  // nearest mesh point. The HIP runs 0.4 mm outside the analytic torus.
  const auto torus = plugins::bullet::load_mesh(haptic::test::source_dir() / "scenes" / "meshes" / "torus.obj");
  const double r = 0.0015;
  auto at = [](double u, double v) {
    const double rho = 0.04 + 0.0154 * std::cos(v);
    return Eigen::Vector3d(rho * std::cos(u), 0.0154 * std::sin(v), -rho * std::sin(u));
  };
  for (bool bullet_tree : {false, true}) {
    auto b = make_mesh_backend(torus, kK, bullet_tree, r);
    Contact c[3];
    approach(*b, at(0.1, 0.0) * 1.4, at(0.1, 0.0), 40, c);
    for (int i = 0; i <= 600; ++i) {
      const double s = i / 600.0;
      const Eigen::Vector3d h = at(0.1 + 0.6 * s, 0.87 * std::sin(2.0 * M_PI * s));  // 1 kHz, <= 0.15 m/s
      REQUIRE(b->query(h, c) == 1);
      if (i % 3) continue;
      Eigen::Vector3d q;
      const double d = mesh_distance(torus, h, q);
      REQUIRE(d < r);
      REQUIRE(std::abs(c[0].depth_m - (r - d)) < kTol);
      REQUIRE((c[0].normal_world - (h - q).normalized()).norm() < kTol);
    }
  }
}

TEST_CASE("sphere probe: the pruned search gives the plain search's contacts to the last bit", "[bullet]") {
  // Separating planes and core boxes only skip triangles the exact test
  // rejects; the triangles tested are tested in the same order with the same
  // bounds, so even the ties between neighbours fall the same way. Both
  // trees, two radii, UV spheres (slivers at the poles) and the torus (concave
  // inside): a slide 1 mm under the grown surface at 8 cm/s over a pole, a
  // fast slide in and out of contact, a random walk and a reset inside.
  const auto torus = plugins::bullet::load_mesh(haptic::test::source_dir() / "scenes" / "meshes" / "torus.obj");
  const plugins::bullet::MeshData meshes[] = {uv_sphere(0.05, 23, 23), uv_sphere(0.05, 71, 71), torus};
  auto backend = [&](const plugins::bullet::MeshData& m, bool bullet_tree, double r, bool prune) {
    auto shape = std::make_unique<plugins::bullet::MeshShape>(plugins::bullet::Pose{}, m, 1.0, bullet_tree, r);
    shape->set_pruning(prune);
    std::vector<std::unique_ptr<plugins::bullet::Shape>> shapes;
    shapes.push_back(std::move(shape));
    return std::make_unique<plugins::bullet::GodObjectBackend>(std::move(shapes),
                                                               std::vector<Material>{Material{kK, 0.0, 0.0}});
  };
  std::size_t touching = 0, ticks = 0;
  for (std::size_t m = 0; m < 3; ++m)
    for (bool bullet_tree : {false, true})
      for (double r : {0.001, 0.002}) {
        if (m == 1 && (bullet_tree || r > 0.001)) continue;  // kept short: the small meshes cover the rest
        auto plain = backend(meshes[m], bullet_tree, r, false);
        auto pruned = backend(meshes[m], bullet_tree, r, true);
        // A point `depth` under the grown surface in direction `dir`: on the
        // spheres radially; on the torus (tube 1.5 cm around a 4 cm ring) at
        // the ring angle of dir and 1.5 times its elevation around the tube,
        // so the paths also reach the concave inside.
        auto surface = [&](const Eigen::Vector3d& dir, double depth) -> Eigen::Vector3d {
          const Eigen::Vector3d d = dir.normalized();
          if (m != 2) return (0.05 + r - depth) * d;
          const double u = std::atan2(-d.z(), d.x()), v = 1.5 * std::asin(d.y()), tube = 0.015 + r - depth;
          const double rho = 0.04 + tube * std::cos(v);
          return Eigen::Vector3d(rho * std::cos(u), tube * std::sin(v), -rho * std::sin(u));
        };
        const Eigen::Vector3d e1 = Eigen::Vector3d(1.0, 0.35, 0.2).normalized();
        const Eigen::Vector3d e2 = e1.cross(Eigen::Vector3d(0.1, 0.2, 1.0)).normalized();
        std::vector<Eigen::Vector3d> path;
        for (int i = 0; i <= 40; ++i) path.push_back(surface(e1, -0.02 * (1.0 - i / 40.0)));
        for (int i = 0; i < 1500; ++i) {
          const double a = 1.6 * i / 1500.0;  // 8 cm/s on the sphere, past the tilted circle's top
          path.push_back(surface(std::cos(a) * e1 + std::sin(a) * e2, 0.001));
        }
        for (int i = 0; i < 800; ++i) {
          const double a = 8.0 * i / 800.0;  // 0.5 m/s, 2.5 mm in and out
          path.push_back(surface(std::cos(a) * e2 + std::sin(a) * e1.cross(e2), 0.001 + 0.0015 * std::sin(0.05 * i)));
        }
        std::mt19937_64 rng(5 + m);
        std::normal_distribution<double> g(0.0, 1.0);
        Eigen::Vector3d dir(0.3, 0.8, -0.4);
        for (int i = 0; i < 800; ++i) {
          dir = (dir + 0.003 * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized();
          path.push_back(surface(dir, 0.0005 + 0.0005 * std::sin(0.01 * i)));
        }
        Contact a[3], b[3];
        for (std::size_t i = 0; i < path.size(); ++i) {
          if (i == path.size() - 300) {
            plain->reset();  // inside (closed meshes push out through the nearest surface)
            pruned->reset();
          }
          const std::size_t na = plain->query(path[i], a), nb = pruned->query(path[i], b);
          INFO("mesh " << m << " bullet " << bullet_tree << " r " << r << " tick " << i);
          REQUIRE(na == nb);
          REQUIRE(plain->proxy_position() == pruned->proxy_position());
          for (std::size_t k = 0; k < na; ++k) {
            REQUIRE(a[k].object == b[k].object);
            REQUIRE(a[k].point_world_m == b[k].point_world_m);
            REQUIRE(a[k].normal_world == b[k].normal_world);
            REQUIRE(a[k].depth_m == b[k].depth_m);
          }
          touching += na > 0;
          ++ticks;
        }
      }
  CHECK(touching > ticks / 2);
}

TEST_CASE("sphere probe: the first pass of dives and the set near slides give the full search's contacts to the last bit",
          "[bullet]") {
  // A dive toward the HIP (after the proxy slid off a face) is first searched
  // over its first kFirstReach; a hit found well inside that part is taken
  // as the full search's. A slide is first tested against the triangles
  // near it; if none is entered, the tree is not searched. Against the plain
  // search (no pruning, no first pass, no set) on a 71 x 71 UV sphere, where
  // the neighbourhood lists near the poles are too long and the searches go
  // down the tree: slides 1 mm under the grown surface over the slivers
  // around a pole at 8 and 30 cm/s, with approaches from 2 cm outside (long
  // searches that hit nothing, so the full search runs).
  constexpr double r = 0.001;
  const auto mesh = uv_sphere(0.05, 71, 71);
  auto backend = [&](bool prune, const plugins::bullet::MeshShape*& view) {
    auto shape = std::make_unique<plugins::bullet::MeshShape>(plugins::bullet::Pose{}, mesh, 1.0, false, r);
    shape->set_pruning(prune);
    view = shape.get();
    std::vector<std::unique_ptr<plugins::bullet::Shape>> shapes;
    shapes.push_back(std::move(shape));
    return std::make_unique<plugins::bullet::GodObjectBackend>(std::move(shapes),
                                                               std::vector<Material>{Material{kK, 0.0, 0.0}});
  };
  const plugins::bullet::MeshShape *plain_mesh = nullptr, *pruned_mesh = nullptr;
  auto plain = backend(false, plain_mesh);
  auto pruned = backend(true, pruned_mesh);
  const double R = 0.05 + r - 0.001;  // the HIP 1 mm under the grown surface
  std::vector<Eigen::Vector3d> path;
  for (double speed : {0.08, 0.3}) {
    // Great circles passing 2 and 5 degrees from the pole (y axis).
    for (double miss : {0.035, 0.087}) {
      const Eigen::Vector3d e1 = Eigen::Vector3d(std::sin(miss), std::cos(miss), 0.0);
      const Eigen::Vector3d e2 = Eigen::Vector3d(0.3, 0.0, 1.0).normalized().cross(e1).normalized();
      const Eigen::Vector3d start = std::cos(-0.3) * e1 + std::sin(-0.3) * e2;
      for (int i = 0; i <= 40; ++i) path.push_back((R + 0.02 * (1.0 - i / 40.0)) * start);
      const int n = int(0.6 * R / (speed / kRate));  // 3 cm of arc
      for (int i = 0; i < n; ++i) {
        const double a = -0.3 + 0.6 * i / n;
        path.push_back(R * (std::cos(a) * e1 + std::sin(a) * e2));
      }
      const Eigen::Vector3d end = path.back();
      for (int i = 0; i <= 40; ++i) path.push_back(end * (1.0 + 0.4 * i / 40.0));  // out again
    }
  }
  Contact a[3], b[3];
  std::size_t touching = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::size_t na = plain->query(path[i], a), nb = pruned->query(path[i], b);
    INFO("tick " << i);
    REQUIRE(na == nb);
    REQUIRE(plain->proxy_position() == pruned->proxy_position());
    for (std::size_t k = 0; k < na; ++k) {
      REQUIRE(a[k].point_world_m == b[k].point_world_m);
      REQUIRE(a[k].normal_world == b[k].normal_world);
      REQUIRE(a[k].depth_m == b[k].depth_m);
    }
    touching += na > 0;
  }
  CHECK(touching > path.size() / 2);
  CHECK(plain_mesh->first_pass_hits() == 0);
  CHECK(plain_mesh->slide_misses_proved() == 0);
  CHECK(pruned_mesh->slide_misses_proved() > path.size() / 20);
  // The first pass answered a good share of the dives (about a quarter of
  // the ticks cross onto a neighbouring triangle).
  CHECK(pruned_mesh->first_pass_hits() > path.size() / 20);
}

TEST_CASE("sphere probe: own tree and Bullet's BVH give the same contacts", "[bullet]") {
  const auto torus = plugins::bullet::load_mesh(haptic::test::source_dir() / "scenes" / "meshes" / "torus.obj");
  auto own = make_mesh_backend(torus, kK, false, 0.001);
  auto bt = make_mesh_backend(torus, kK, true, 0.001);
  Contact a[3], b[3];
  std::size_t touching = 0;
  for (int i = 0; i <= 4000; ++i) {
    const double s = i / 1000.0;
    const double rr = 0.052 + 0.004 * std::sin(7.0 * s) + (i % 500 < 20 ? 0.01 : 0.0);
    const Eigen::Vector3d h(rr * std::cos(s) * std::cos(3 * s), 0.3 * rr * std::sin(s), rr * std::cos(s) * std::sin(3 * s));
    const std::size_t na = own->query(h, a), nb = bt->query(h, b);
    REQUIRE(na == nb);
    touching += na > 0;
    for (std::size_t k = 0; k < na; ++k) {
      REQUIRE(std::abs(a[k].depth_m - b[k].depth_m) < 1e-12);
      REQUIRE((a[k].normal_world - b[k].normal_world).norm() < 1e-12);
    }
    REQUIRE((own->proxy_position() - bt->proxy_position()).norm() < 1e-12);
  }
  CHECK(touching > 1000);
}

TEST_CASE("closed mesh: a proxy reset inside is pushed out through the nearest surface", "[bullet]") {
  // A UV sphere of n x n cells, r = 5 cm. Facets lie inside the sphere by
  // at most R (1 - cos(a)), a = the angular radius of a cell (its half
  // diagonal, 2 pi / n by pi / n at the equator); facet normals tilt from
  // the radial by at most a. So the depth of a HIP 2 mm inside is 2 mm to
  // within (R + 2 mm)(1 - cos a), and the normal within a of the radial:
  // 64 um and 0.050 rad for n = 71 (7 um and 0.016 rad for the CHAI3D
  // scene's 224). The scene's file is checked closed; the resets run on the
  // 71 x 71 sphere built in memory (building a 100k-triangle mesh four times
  // was most of this test's time under the sanitizers).
  const auto file = haptic::test::source_dir() / "scenes" / "meshes" / "sphere_224x224.obj";
  CHECK(plugins::bullet::MeshShape(plugins::bullet::Pose{}, plugins::bullet::load_mesh(file), 1.0, false).closed());
  const int n = 71;
  const auto data = uv_sphere(0.05, n, n);
  const plugins::bullet::MeshShape shape(plugins::bullet::Pose{}, data, 1.0, false);
  CHECK(shape.closed());
  const double a = 0.5 * std::hypot(2.0 * M_PI / n, M_PI / n);
  const double depth_tol = (0.05 + 0.002) * (1.0 - std::cos(a)) + 1e-9;
  for (bool bullet_tree : {false, true}) {
    for (double r : {0.0, 0.001}) {
      auto b = make_mesh_backend(data, kK, bullet_tree, r);
      for (const Eigen::Vector3d& dir : {Eigen::Vector3d(1, 0.2, 0.3), Eigen::Vector3d(-0.3, 0.8, -0.5),
                                        Eigen::Vector3d(0.1, -0.4, 1.0)}) {
        const Eigen::Vector3d nrm = dir.normalized();
        const Eigen::Vector3d hip = (0.05 - 0.002) * nrm;
        CHECK(shape.contains(hip));
        CHECK_FALSE(shape.contains(0.051 * nrm));
        b->reset();
        Contact c[3];
        REQUIRE(b->query(hip, c) >= 1);
        INFO("bullet tree " << bullet_tree << ", r " << r << ", depth " << c[0].depth_m);
        CHECK(std::abs(c[0].depth_m - (0.002 + r)) < depth_tol);
        CHECK(std::acos(std::min(1.0, c[0].normal_world.dot(nrm))) < a);
        CHECK((b->proxy_position() - hip).dot(nrm) > 0.0);  // outside, above the HIP
        // Coming back out releases it.
        CHECK(approach(*b, hip, 0.06 * nrm, 20, c) == 0);
      }
      if (bullet_tree || r > 0.0) continue;
      // Deep inside (centre): still out through the nearest facet.
      b->reset();
      Contact c[3];
      REQUIRE(b->query({0.0, 0.0, 0.001}, c) >= 1);
      CHECK(c[0].depth_m > 0.0489);
    }
  }
}

// An L-shaped prism, |z| <= 1 cm, section [0,2]x[0,1] + [0,1]x[0,2] cm,
// wound outward: a closed mesh with a concave (reflex) edge along z at
// x = y = 1 cm.
plugins::bullet::MeshData l_prism() {
  const double c = 0.01, h = 0.01;
  const Eigen::Vector2d p[6] = {{0, 0}, {2 * c, 0}, {2 * c, c}, {c, c}, {c, 2 * c}, {0, 2 * c}};  // CCW
  plugins::bullet::MeshData m;
  for (const auto& q : p) m.vertices.emplace_back(q.x(), q.y(), -h);
  for (const auto& q : p) m.vertices.emplace_back(q.x(), q.y(), h);
  const int fan[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}};  // inside the L, CCW seen from +z
  for (const auto& t : fan) {
    m.triangles.push_back({t[0] + 6, t[1] + 6, t[2] + 6});  // top, normal +z
    m.triangles.push_back({t[0], t[2], t[1]});              // bottom, normal -z
  }
  for (int i = 0; i < 6; ++i) {  // sides: (a, b, c) with b - a along the edge is outward for a CCW section
    const int a = i, b = (i + 1) % 6;
    m.triangles.push_back({a, b, b + 6});
    m.triangles.push_back({a, b + 6, a + 6});
  }
  return m;
}

TEST_CASE("closed mesh with a concave fold: a reset sphere probe clears both faces", "[bullet]") {
  const auto mesh = l_prism();
  const plugins::bullet::MeshShape shape(plugins::bullet::Pose{}, mesh, 1.0, false, 0.0);
  REQUIRE(shape.closed());
  const double r = 0.001;
  for (bool bullet_tree : {false, true}) {
    auto b = make_mesh_backend(mesh, kK, bullet_tree, r);
    // 0.5 mm under the inner face y = 1 cm, 0.5 mm from the inner face
    // x = 1 cm: off the nearest face alone the probe would sit 0.5 mm into
    // the other one. It must clear both: at x = y = 1 cm + r.
    const Eigen::Vector3d hip(0.0105, 0.0095, 0.0);
    b->reset();
    Contact c[3];
    const std::size_t n = b->query(hip, c);
    INFO("bullet tree " << bullet_tree << ", proxy " << b->proxy_position().transpose() * 1e3 << " mm");
    REQUIRE(n == 2);
    CHECK(b->proxy_position().x() == Approx(0.01 + r).margin(1e-8));
    CHECK(b->proxy_position().y() == Approx(0.01 + r).margin(1e-8));
    double depth_x = 0.0, depth_y = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (c[i].normal_world.isApprox(Eigen::Vector3d::UnitX(), 1e-9)) depth_x = c[i].depth_m;
      if (c[i].normal_world.isApprox(Eigen::Vector3d::UnitY(), 1e-9)) depth_y = c[i].depth_m;
    }
    CHECK(depth_x == Approx(0.01 + r - hip.x()).margin(1e-9));
    CHECK(depth_y == Approx(0.01 + r - hip.y()).margin(1e-9));
  }
}

TEST_CASE("open mesh: a proxy reset under a sheet or inside an open sphere stays free (unchanged)", "[bullet]") {
  // An open sheet has no inside; a sphere with one cell removed is not closed.
  auto sheet = make_mesh_backend(grid(0.1, 4), kK);
  Contact c[3];
  CHECK(sheet->query({0.01, -0.002, 0.0}, c) == 0);
  CHECK((sheet->proxy_position() - Eigen::Vector3d(0.01, -0.002, 0.0)).norm() == 0.0);
  auto holed = uv_sphere(0.05, 23, 23);
  holed.triangles.erase(holed.triangles.begin() + 300, holed.triangles.begin() + 302);
  const plugins::bullet::MeshShape open_shape(plugins::bullet::Pose{}, holed, 1.0, false);
  const plugins::bullet::MeshShape closed_shape(plugins::bullet::Pose{}, uv_sphere(0.05, 23, 23), 1.0, false);
  CHECK_FALSE(open_shape.closed());
  CHECK(closed_shape.closed());
  CHECK_FALSE(open_shape.contains({0.0, 0.0, 0.01}));
  auto b = make_mesh_backend(holed, kK);
  CHECK(b->query({0.0, 0.0, 0.01}, c) == 0);
  // Then it is held from inside by the triangle it crosses (two-sided).
  CHECK(approach(*b, {0.0, 0.0, 0.01}, {0.0, 0.0, 0.052}, 60, c) == 1);
  CHECK(c[0].normal_world.z() < -0.98);  // facets tilt by up to 8.7 deg
  // With a probe radius the sheet is a thin solid: a start within r of it is
  // pushed out to the HIP's side.
  auto grown_sheet = make_mesh_backend(grid(0.1, 4), kK, false, 0.001);
  REQUIRE(grown_sheet->query({0.01, -0.0004, 0.0}, c) == 1);
  CHECK((c[0].normal_world + Eigen::Vector3d::UnitY()).norm() < 1e-12);
  CHECK(std::abs(c[0].depth_m - 0.0006) < kTol);
  // The box mesh of the tests is closed, the sheet is not.
  CHECK(plugins::bullet::MeshShape(plugins::bullet::Pose{}, box_mesh({0.01, 0.01, 0.01}), 1.0, false).closed());
  CHECK_FALSE(plugins::bullet::MeshShape(plugins::bullet::Pose{}, grid(0.1, 4), 1.0, false).closed());
}

TEST_CASE("probe radius > 0 is accepted on meshes, hulls and finite cylinders", "[bullet]") {
  SceneObject mesh;
  mesh.shape = ShapeType::mesh;
  mesh.mesh_file = haptic::test::source_dir() / "scenes" / "meshes" / "torus.obj";
  SceneObject hull;
  hull.shape = ShapeType::convex_hull;
  for (int i = 0; i < 8; ++i) hull.points_m.emplace_back(i & 1 ? 0.01 : -0.01, i & 2 ? 0.01 : -0.01, i & 4 ? 0.01 : -0.01);
  SceneObject cyl;
  cyl.shape = ShapeType::cylinder;
  cyl.radius_m = 0.01;
  cyl.length_m = 0.02;
  for (const auto& o : {mesh, hull, cyl}) CHECK_NOTHROW(make({o}, {{"probe_radius", "1 mm"}}));
}
