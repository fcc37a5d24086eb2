#include "mesh_shape.hpp"

#include <algorithm>
#include <stdexcept>

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btTriangleCallback.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>

namespace haptic::plugins::bullet {

namespace {
constexpr double kBaryTol = 1e-9;  // triangles grown by this (barycentric) so shared edges never leak
// Margin of a triangle's neighbourhood box: a fraction of its size, so a
// proxy sliding a little past an edge is still inside (and > kSkin).
constexpr double kNearFraction = 0.15;
constexpr double kNearMin = 1e-8;  // m
constexpr std::size_t kMaxNear = 48;  // longer lists are slower than the tree
}

MeshShape::MeshShape(const Pose& pose, const MeshData& mesh, double scale, bool bullet_tree) {
  std::vector<Eigen::Vector3d> world(mesh.vertices.size());
  for (std::size_t i = 0; i < world.size(); ++i) world[i] = pose.to_world(scale * mesh.vertices[i]);
  std::vector<Triangle> tris;
  std::vector<Eigen::AlignedBox3d> boxes;
  std::vector<std::array<int, 3>> kept;
  tris.reserve(mesh.triangles.size());
  boxes.reserve(mesh.triangles.size());
  Eigen::AlignedBox3d all;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &p0 = world[t[0]], &p1 = world[t[1]], &p2 = world[t[2]];
    const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0, N = e1.cross(e2);
    const double n2 = N.squaredNorm();
    if (!(n2 > 0.0)) continue;  // degenerate: no area, nothing to touch
    Triangle tri;
    tri.v0 = p0;
    tri.n = N / std::sqrt(n2);
    tri.d = tri.n.dot(p0);
    tri.du = e2.cross(N) / n2;
    tri.dv = N.cross(e1) / n2;
    tris.push_back(tri);
    kept.push_back(t);
    Eigen::AlignedBox3d box(p0);
    box.extend(p1);
    box.extend(p2);
    box.min().array() -= 1e-9;
    box.max().array() += 1e-9;
    boxes.push_back(box);
    all.extend(box);
  }
  if (tris.empty()) throw std::invalid_argument("every triangle of the mesh is degenerate");
  bounds_.min = all.min();
  bounds_.max = all.max();
  bounds_.unbounded = false;
  if (bullet_tree) {
    triangles_ = std::move(tris);
    bt_vertices_.reserve(world.size() * 3);
    for (const auto& v : world) bt_vertices_.insert(bt_vertices_.end(), {v.x(), v.y(), v.z()});
    for (const auto& t : kept) bt_indices_.insert(bt_indices_.end(), {t[0], t[1], t[2]});
    bt_array_ = std::make_unique<btTriangleIndexVertexArray>(int(kept.size()), bt_indices_.data(),
                                                             int(3 * sizeof(int)), int(world.size()),
                                                             bt_vertices_.data(), int(3 * sizeof(double)));
    bt_shape_ = std::make_unique<btBvhTriangleMeshShape>(bt_array_.get(), true, true);
    return;
  }
  std::vector<int> order;
  tree_.build(boxes, order, 4);
  triangles_.resize(tris.size());
  std::vector<Eigen::AlignedBox3d> sorted_boxes(tris.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    triangles_[i] = tris[order[i]];
    sorted_boxes[i] = boxes[order[i]];
  }
  near_box_.resize(tris.size());
  near_begin_.reserve(tris.size() + 1);
  std::vector<std::uint32_t> list;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    Eigen::AlignedBox3d region = sorted_boxes[i];
    const double margin = std::max(kNearMin, kNearFraction * region.sizes().maxCoeff());
    region.min().array() -= margin;
    region.max().array() += margin;
    near_box_[i] = region;
    list.clear();
    tree_.box_query(region.min(), region.max(), [&](std::uint32_t j) {
      if (sorted_boxes[j].intersects(region)) list.push_back(j);
    });
    near_begin_.push_back(std::uint32_t(near_.size()));
    if (list.size() <= kMaxNear) near_.insert(near_.end(), list.begin(), list.end());
  }
  near_begin_.push_back(std::uint32_t(near_.size()));
}

MeshShape::~MeshShape() = default;

bool MeshShape::crosses(const Triangle& tri, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        double& best, double& side) noexcept {
  const double s0 = tri.n.dot(a) - tri.d;
  const double s1 = tri.n.dot(b) - tri.d;
  // A segment that ends exactly on the plane counts as crossing it, so a HIP
  // landing on a sheet cannot step through it on the next tick.
  if (!((s0 > 0.0 && s1 <= 0.0) || (s0 < 0.0 && s1 >= 0.0))) return false;
  const double t = s0 / (s0 - s1);
  if (t > best) return false;
  const Eigen::Vector3d w = a + t * (b - a) - tri.v0;
  const double u = w.dot(tri.du), v = w.dot(tri.dv);
  if (u < -kBaryTol || v < -kBaryTol || u + v > 1.0 + kBaryTol) return false;
  best = t;
  side = s0 > 0.0 ? 1.0 : -1.0;
  return true;
}

namespace {

struct BulletCallback final : btTriangleCallback {
  const std::vector<MeshShape::Triangle>* tris;
  Eigen::Vector3d a, b;
  double best;
  double side = 1.0;
  int found = -1;
  void processTriangle(btVector3*, int, int index) override {
    if (MeshShape::crosses((*tris)[std::size_t(index)], a, b, best, side)) found = index;
  }
};

}  // namespace

bool MeshShape::intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                          SegmentHit& hit) const noexcept {
  double best = t_max, side = 1.0;
  int found = -1;
  if (bt_shape_) {
    BulletCallback cb;
    cb.tris = &triangles_;
    cb.a = a;
    cb.b = b;
    cb.best = t_max;
    const Eigen::Vector3d end = a + t_max * (b - a);
    bt_shape_->performRaycast(&cb, btVector3(a.x(), a.y(), a.z()), btVector3(end.x(), end.y(), end.z()));
    best = cb.best;
    side = cb.side;
    found = cb.found;
  } else {
    const Eigen::Vector3d inv = safe_inverse(b - a);
    tree_.segment_query(a, inv, best, [&](std::uint32_t first, std::uint32_t count, double& t_best) {
      for (std::uint32_t k = first; k < first + count; ++k) {
        double s;
        if (crosses(triangles_[k], a, b, t_best, s)) {
          found = int(k);
          side = s;
        }
      }
    });
  }
  return finish(a, b, best, side, found, hit);
}

bool MeshShape::intersect_near(int feature, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                               SegmentHit& hit) const noexcept {
  if (feature < 0 || std::size_t(feature) >= near_box_.size()) return intersect(a, b, t_max, hit);
  const std::uint32_t begin = near_begin_[std::size_t(feature)], end = near_begin_[std::size_t(feature) + 1];
  const Eigen::AlignedBox3d& region = near_box_[std::size_t(feature)];
  if (begin == end || !region.contains(a)) return intersect(a, b, t_max, hit);
  // Part of the segment inside the region: [0, t_exit].
  const Eigen::Vector3d u = b - a;
  double t_exit = t_max;
  for (int i = 0; i < 3; ++i) {
    if (u[i] > 0.0) t_exit = std::min(t_exit, (region.max()[i] - a[i]) / u[i]);
    if (u[i] < 0.0) t_exit = std::min(t_exit, (region.min()[i] - a[i]) / u[i]);
  }
  // Every triangle crossing that part meets the region, so it is listed: a
  // hit found there is the first hit of the whole segment.
  double best = t_exit, side = 1.0;
  int found = -1;
  for (std::uint32_t k = begin; k < end; ++k) {
    double s;
    if (crosses(triangles_[near_[k]], a, b, best, s)) {
      found = int(near_[k]);
      side = s;
    }
  }
  if (found >= 0) return finish(a, b, best, side, found, hit);
  if (t_exit >= t_max) return false;
  return intersect(a, b, t_max, hit);
}

bool MeshShape::finish(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double best, double side, int found,
                       SegmentHit& hit) const noexcept {
  if (found < 0) return false;
  const Triangle& tri = triangles_[std::size_t(found)];
  const Eigen::Vector3d x = a + best * (b - a);
  hit.t = best;
  hit.normal = side * tri.n;
  hit.point = x - (tri.n.dot(x) - tri.d) * tri.n;
  hit.feature = found;
  return true;
}

bool MeshShape::supports(int feature, const Eigen::Vector3d& p) const noexcept {
  const Triangle& tri = triangles_[std::size_t(feature)];
  const Eigen::Vector3d w = p - tri.v0;
  const double u = w.dot(tri.du), v = w.dot(tri.dv);
  return u >= -kBaryTol && v >= -kBaryTol && u + v <= 1.0 + kBaryTol;
}

}  // namespace haptic::plugins::bullet
