#pragma once
// Helpers for the bullet plugin tests: build a backend from objects, move
// the HIP along a straight line tick by tick.
#include <memory>
#include <vector>

#include "bullet_plugin.hpp"
#include "god_object_backend.hpp"
#include "haptic/config.hpp"

namespace haptic::test::bullet {

inline std::unique_ptr<plugins::bullet::GodObjectBackend> make(std::vector<SceneObject> objects,
                                                               nlohmann::json config = nlohmann::json::object()) {
  const auto* d = plugins::bullet::descriptor();
  const Config c = validate_config(config, d->keys, d->key_count, "test: collision", "plugin \"bullet\"");
  return plugins::bullet::make_backend(objects, c, "test: collision");
}

// Moves the HIP from `from` to `to` in `steps` ticks; returns the last
// tick's contact count (contacts in `out`).
inline std::size_t approach(CollisionBackend& b, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                            int steps, std::span<Contact> out) {
  std::size_t n = 0;
  for (int i = 0; i <= steps; ++i) n = b.query(from + (to - from) * (double(i) / steps), out);
  return n;
}

}  // namespace haptic::test::bullet

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh_loader.hpp"
#include "mesh_shape.hpp"
#include "pose.hpp"

namespace haptic::test::bullet {

// UV sphere like CHAI3D's cCreateSphere: (stacks + 1) x (slices + 1) grid,
// two triangles per cell (degenerate at the poles).
inline plugins::bullet::MeshData uv_sphere(double radius, int slices, int stacks) {
  plugins::bullet::MeshData m;
  for (int i = 0; i <= stacks; ++i) {
    const double th = M_PI * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double ph = 2.0 * M_PI * j / slices;
      m.vertices.emplace_back(radius * std::sin(th) * std::cos(ph), radius * std::cos(th),
                              -radius * std::sin(th) * std::sin(ph));
    }
  }
  const int row = slices + 1;
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const int a = i * row + j, b = a + 1, c = a + row, d = c + 1;
      m.triangles.push_back({a, c, d});
      m.triangles.push_back({a, d, b});
    }
  return m;
}

// A flat square sheet in the plane y = 0, side `size`, n x n cells.
inline plugins::bullet::MeshData grid(double size, int n) {
  plugins::bullet::MeshData m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.vertices.emplace_back(size * (double(j) / n - 0.5), 0.0, size * (double(i) / n - 0.5));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
      m.triangles.push_back({a, c, d});
      m.triangles.push_back({a, d, b});
    }
  return m;
}

// The box |x_i| <= half_i as 12 triangles, wound outward (a closed mesh).
inline plugins::bullet::MeshData box_mesh(const Eigen::Vector3d& half) {
  plugins::bullet::MeshData m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(), i & 4 ? half.z() : -half.z());
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

// Exact distance from x to a triangle (independent of the plugin): the
// plane if x projects inside, else the nearest of the three edges.
inline double triangle_distance(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c, Eigen::Vector3d& nearest) {
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d p = x - n.dot(x - a) * n;
  const bool inside = (b - a).cross(p - a).dot(n) >= 0 && (c - b).cross(p - b).dot(n) >= 0 &&
                      (a - c).cross(p - c).dot(n) >= 0;
  if (inside) {
    nearest = p;
    return (x - p).norm();
  }
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d ends[4] = {a, b, c, a};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = ends[i + 1] - ends[i];
    const double s = std::clamp((x - ends[i]).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector3d q = ends[i] + s * e;
    if ((x - q).norm() < best) {
      best = (x - q).norm();
      nearest = q;
    }
  }
  return best;
}

// A backend over meshes built in memory (file loading is tested apart).
inline std::unique_ptr<plugins::bullet::GodObjectBackend> make_mesh_backend(
    const plugins::bullet::MeshData& mesh, double stiffness, bool bullet_tree = false, double probe_radius = 0.0,
    const plugins::bullet::Pose& pose = plugins::bullet::Pose{}) {
  std::vector<std::unique_ptr<plugins::bullet::Shape>> shapes;
  shapes.push_back(std::make_unique<plugins::bullet::MeshShape>(pose, mesh, 1.0, bullet_tree, probe_radius));
  return std::make_unique<plugins::bullet::GodObjectBackend>(std::move(shapes),
                                                             std::vector<Material>{Material{stiffness, 0.0, 0.0}});
}

// Total force a stiffness-only renderer would command: sum of k d n.
inline Eigen::Vector3d spring_force(std::span<const Contact> contacts) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const auto& c : contacts) f += c.material.stiffness_N_per_m * c.depth_m * c.normal_world;
  return f;
}

}  // namespace haptic::test::bullet
