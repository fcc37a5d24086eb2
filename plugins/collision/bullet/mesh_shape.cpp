#include "mesh_shape.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btTriangleCallback.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>

#include "grown_entry.hpp"
#include "mesh_topology.hpp"

namespace haptic::plugins::bullet {

namespace {
constexpr double kBaryTol = 1e-9;  // triangles grown by this (barycentric) so shared edges never leak
// Margin of a triangle's neighbourhood box: a fraction of its size, so a
// proxy sliding a little past an edge is still inside (and > kSkin).
constexpr double kNearFraction = 0.15;
constexpr double kNearMin = 1e-8;  // m
constexpr std::size_t kMaxNear = 48;        // longer lists are slower than the tree
constexpr std::size_t kMaxNearGrown = 128;  // r > 0: neighbourhoods hold the triangles within 2 r
// Triangles thinner than this (area / longest edge^2) have no usable normal.
constexpr double kSliver = 1e-12;
// Vertices closer than this fraction of the mesh size are welded (topology only).
constexpr double kWeldFraction = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Tree start nodes (r > 0): the box around a segment is grown by this times
// r, and other boxes must stay kStartSlack (m) clear of it, far above the
// rounding of the slab test.
constexpr double kStartRoom = 0.3;
// Slides (segments up to r / 2, r > 0) are first checked against the
// triangles near them (MeshShape::slide_misses), at most this many.
constexpr std::size_t kMaxSlideSet = 512;
constexpr double kSlideRoom = 0.3;  // times r, room around a slide's box
constexpr double kStartSlack = 1e-9;

}  // namespace

MeshShape::MeshShape(const Pose& pose, const MeshData& mesh, double scale, bool bullet_tree, double probe_radius_m)
    : r_(probe_radius_m) {
  std::vector<Eigen::Vector3d> world(mesh.vertices.size());
  for (std::size_t i = 0; i < world.size(); ++i) world[i] = pose.to_world(scale * mesh.vertices[i]);
  std::vector<Triangle> tris;
  std::vector<std::array<Eigen::Vector3d, 2>> edges;
  std::vector<Eigen::Vector4d> spheres;
  std::vector<std::array<double, 3>> heights;
  std::vector<std::array<Eigen::Vector3d, 3>> corners;
  std::vector<Eigen::AlignedBox3d> boxes;
  std::vector<std::array<int, 3>> kept;
  tris.reserve(mesh.triangles.size());
  boxes.reserve(mesh.triangles.size());
  Eigen::AlignedBox3d all;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &p0 = world[t[0]], &p1 = world[t[1]], &p2 = world[t[2]];
    const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0, N = e1.cross(e2);
    const double n2 = N.squaredNorm();
    const double longest2 = std::max({e1.squaredNorm(), e2.squaredNorm(), (p2 - p1).squaredNorm()});
    if (!(n2 > 0.0) || std::sqrt(n2) <= kSliver * longest2) continue;  // no area: nothing to touch
    Triangle tri;
    tri.v0 = p0;
    tri.n = N / std::sqrt(n2);
    tri.d = tri.n.dot(p0);
    tri.du = e2.cross(N) / n2;
    tri.dv = N.cross(e1) / n2;
    tris.push_back(tri);
    edges.push_back({e1, e2});
    const double area2 = std::sqrt(n2);  // |N| = twice the area
    heights.push_back({area2 / e1.norm(), area2 / (e2 - e1).norm(), area2 / e2.norm()});
    const Eigen::Vector3d centre = (p0 + p1 + p2) / 3.0;
    spheres.emplace_back(centre.x(), centre.y(), centre.z(),
                         std::sqrt(std::max({(p0 - centre).squaredNorm(), (p1 - centre).squaredNorm(),
                                             (p2 - centre).squaredNorm()})) *
                                 (1.0 + 1e-12) +
                             1e-15);
    corners.push_back({p0, p1, p2});
    kept.push_back(t);
    Eigen::AlignedBox3d box(p0);
    box.extend(p1);
    box.extend(p2);
    box.min().array() -= 1e-9 + r_;
    box.max().array() += 1e-9 + r_;
    boxes.push_back(box);
    all.extend(box);
  }
  if (tris.empty()) throw std::invalid_argument("every triangle of the mesh is degenerate");
  if (r_ > 0.0) planes_.reset(tris.size());
  bounds_.min = all.min();
  bounds_.max = all.max();
  bounds_.unbounded = false;
  const MeshTopology topo = build_topology(corners, kWeldFraction * all.sizes().maxCoeff());
  closed_ = topo.closed;
  orientation_ = topo.orientation;
  if (closed_) {
    vertex_normals_ = topo.vertex_normals;
    edge_normals_ = topo.edge_normals;
  }
  std::vector<int> order;
  tree_.build(boxes, order, 4);
  if (bullet_tree) {
    // Bullet indexes triangles in file order; the own tree answers nearest-
    // point queries through tree_order_.
    triangles_ = std::move(tris);
    edges_ = std::move(edges);
    spheres_ = std::move(spheres);
    heights_ = std::move(heights);
    if (closed_) {
      tri_vertices_ = topo.tri_vertices;
      tri_edges_ = topo.tri_edges;
    }
    tree_order_ = order;
    bt_vertices_.reserve(world.size() * 3);
    for (const auto& v : world) bt_vertices_.insert(bt_vertices_.end(), {v.x(), v.y(), v.z()});
    for (const auto& t : kept) bt_indices_.insert(bt_indices_.end(), {t[0], t[1], t[2]});
    bt_array_ = std::make_unique<btTriangleIndexVertexArray>(int(kept.size()), bt_indices_.data(),
                                                             int(3 * sizeof(int)), int(world.size()),
                                                             bt_vertices_.data(), int(3 * sizeof(double)));
    bt_shape_ = std::make_unique<btBvhTriangleMeshShape>(bt_array_.get(), true, true);
    return;
  }
  triangles_.resize(tris.size());
  edges_.resize(tris.size());
  if (r_ > 0.0) {
    spheres_.resize(tris.size());
    heights_.resize(tris.size());
  }
  if (closed_) {
    tri_vertices_.resize(tris.size());
    tri_edges_.resize(tris.size());
  }
  std::vector<Eigen::AlignedBox3d> sorted_boxes(tris.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    triangles_[i] = tris[order[i]];
    edges_[i] = edges[order[i]];
    if (r_ > 0.0) {
      spheres_[i] = spheres[order[i]];
      heights_[i] = heights[order[i]];
    }
    sorted_boxes[i] = boxes[order[i]];
    if (closed_) {
      tri_vertices_[i] = topo.tri_vertices[order[i]];
      tri_edges_[i] = topo.tri_edges[order[i]];
    }
  }
  near_box_.resize(tris.size());
  near_begin_.reserve(tris.size() + 1);
  const std::size_t max_near = r_ > 0.0 ? kMaxNearGrown : kMaxNear;
  std::vector<std::uint32_t> list;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    Eigen::AlignedBox3d region = sorted_boxes[i];  // already grown by r
    const Eigen::Vector3d core = region.sizes() - Eigen::Vector3d::Constant(2.0 * (r_ + 1e-9));
    const double margin = std::max(kNearMin, kNearFraction * core.maxCoeff());
    region.min().array() -= margin;
    region.max().array() += margin;
    near_box_[i] = region;
    list.clear();
    tree_.box_query(region.min(), region.max(), [&](std::uint32_t j) {
      if (sorted_boxes[j].intersects(region)) list.push_back(j);
    });
    near_begin_.push_back(std::uint32_t(near_.size()));
    if (list.size() <= max_near) near_.insert(near_.end(), list.begin(), list.end());
  }
  near_begin_.push_back(std::uint32_t(near_.size()));
  if (r_ > 0.0) slide_set_.resize(kMaxSlideSet);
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

double MeshShape::distance(std::size_t k, const Eigen::Vector3d& x, Eigen::Vector3d& c,
                           int& region) const noexcept {
  const Triangle& tri = triangles_[k];
  const Eigen::Vector3d w = x - tri.v0;
  const double u = w.dot(tri.du), v = w.dot(tri.dv);
  const double s = tri.n.dot(x) - tri.d;
  if (u >= 0.0 && v >= 0.0 && u + v <= 1.0) {
    c = x - s * tri.n;
    region = 0;
    return std::abs(s);
  }
  // Outside the face: the nearest point is on an edge whose line x lies
  // beyond (v < 0: edge 0 = v0 v1; u + v > 1: edge 1 = v1 v2; u < 0: edge 2
  // = v2 v0), one or two of them.
  const Eigen::Vector3d& e1 = edges_[k][0];
  const Eigen::Vector3d& e2 = edges_[k][1];
  const Eigen::Vector3d v1 = tri.v0 + e1, v2 = tri.v0 + e2;
  const Eigen::Vector3d starts[3] = {tri.v0, v1, v2};
  const Eigen::Vector3d dirs[3] = {e1, e2 - e1, -e2};
  const bool beyond[3] = {v < 0.0, u + v > 1.0, u < 0.0};
  double best2 = kInf;
  for (int j = 0; j < 3; ++j) {
    if (!beyond[j]) continue;
    const double len2 = dirs[j].squaredNorm();
    double q = (x - starts[j]).dot(dirs[j]) / len2;
    q = q < 0.0 ? 0.0 : (q > 1.0 ? 1.0 : q);
    const Eigen::Vector3d p = starts[j] + q * dirs[j];
    const double d2 = (x - p).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      c = p;
      region = q <= 0.0 ? 4 + j : (q >= 1.0 ? 4 + (j + 1) % 3 : 1 + j);
    }
  }
  return std::sqrt(best2);
}

bool MeshShape::grown_crosses_near(std::size_t k, const Eigen::Vector3d& a, const Eigen::Vector3d& u, double len,
                                   double& best, GrownHit& h) const noexcept {
  bool measured = false;
  const bool hit = grown_crosses_exact(k, a, u, len, best, h, measured);
  if (!measured && prune_) {
    // Rejected before any exact distance: take a plane at the start, so the
    // next queries nearby reject this triangle at once.
    Eigen::Vector3d c;
    int region;
    refresh_plane(k, a, c, distance(k, a, c, region));
  }
  return hit;
}

bool MeshShape::grown_crosses_exact(std::size_t k, const Eigen::Vector3d& a, const Eigen::Vector3d& u, double len,
                                    double& best, GrownHit& h, bool& measured) const noexcept {
  const Triangle& tri = triangles_[k];
  // The grown triangle lies within the slab |n . x - d| <= r: start there.
  const double s0 = tri.n.dot(a) - tri.d, su = tri.n.dot(u);
  double t0 = 0.0;
  if (su != 0.0) {
    double ta = (-r_ - s0) / su, tb = (r_ - s0) / su;
    if (ta > tb) std::swap(ta, tb);
    if (tb < 0.0) return false;
    t0 = ta > 0.0 ? ta : 0.0;
  } else if (std::abs(s0) > r_ + kInsideTol) {
    return false;
  }
  if (t0 >= best) return false;
  {
    // Lower bound of the distance at the start: height over the plane and
    // distance beyond the farthest edge line; f is 1-Lipschitz along the
    // segment, so a start farther than r + the rest of the segment misses.
    const Eigen::Vector3d x0 = a + t0 * u;
    const Eigen::Vector3d w = x0 - tri.v0;
    const double bu = w.dot(tri.du), bv = w.dot(tri.dv), s = s0 + t0 * su;
    const std::array<double, 3>& height = heights_[k];
    double out = -bv * height[0];
    const double o1 = (bu + bv - 1.0) * height[1], o2 = -bu * height[2];
    out = o1 > out ? o1 : out;
    out = o2 > out ? o2 : out;
    out = out > 0.0 ? out : 0.0;
    const double reach = r_ + (best - t0) * len;
    if (s * s + out * out > reach * reach) return false;
  }
  double t;
  Eigen::Vector3d c;
  int region;
  auto dist = [&](const Eigen::Vector3d& x, Eigen::Vector3d& ck) noexcept {
    const double d = distance(k, x, ck, region);
    if (!measured) {
      if (prune_) refresh_plane(k, x, ck, d);
      measured = true;
    }
    return d;
  };
  if (!grown_entry(dist, a, u, r_, t0, best, t, c)) return false;
  best = t;
  h.k = int(k);
  h.c = c;
  return true;
}

void MeshShape::grown_surface(std::size_t k, const Eigen::Vector3d& x, const Eigen::Vector3d& c, int region,
                              double d, SegmentHit& hit) const noexcept {
  const Triangle& tri = triangles_[k];
  Eigen::Vector3d n;
  if (region == 0 || !(d > 1e-15)) {
    n = tri.n.dot(x) - tri.d >= 0.0 ? tri.n : Eigen::Vector3d(-tri.n);  // the offset face, exactly
  } else {
    n = (x - c) / d;
  }
  hit.normal = n;
  hit.point = c + r_ * n;
  hit.feature = feature_of(k, region);
}

void MeshShape::finish_grown(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t, const GrownHit& g,
                             SegmentHit& hit) const noexcept {
  const Eigen::Vector3d x = a + t * (b - a);
  Eigen::Vector3d c;
  int region;
  const double d = distance(std::size_t(g.k), x, c, region);
  hit.t = t;
  grown_surface(std::size_t(g.k), x, c, region, d, hit);
}

namespace {

// Where a + t u (a inside `region`) leaves the region, at most t_max.
double region_exit(const Eigen::AlignedBox3d& region, const Eigen::Vector3d& a, const Eigen::Vector3d& u,
                   double t_max) noexcept {
  double t_exit = t_max;
  for (int i = 0; i < 3; ++i) {
    if (u[i] > 0.0) t_exit = std::min(t_exit, (region.max()[i] - a[i]) / u[i]);
    if (u[i] < 0.0) t_exit = std::min(t_exit, (region.min()[i] - a[i]) / u[i]);
  }
  return t_exit;
}

struct BulletCallback final : btTriangleCallback {
  const MeshShape* mesh;
  const std::vector<MeshShape::Triangle>* tris;
  Eigen::Vector3d a, b;
  double best;
  double side = 1.0;
  int found = -1;
  bool grown = false;
  MeshShape::GrownHit g;
  BulletCallback(const MeshShape* m, const std::vector<MeshShape::Triangle>* t, const Eigen::Vector3d& from,
                 const Eigen::Vector3d& to, double t_max, bool grown_probe)
      : mesh(m), tris(t), a(from), b(to), best(t_max), grown(grown_probe) {}
  void processTriangle(btVector3*, int, int index) override {
    if (grown) {
      if (mesh->grown_crosses(std::size_t(index), a, b - a, (b - a).norm(), best, g)) found = index;
    } else if (MeshShape::crosses((*tris)[std::size_t(index)], a, b, best, side)) {
      found = index;
    }
  }
};

}  // namespace

bool MeshShape::intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                          SegmentHit& hit) const noexcept {
  if (r_ > 0.0) return intersect_grown(a, b, t_max, hit);
  double best = t_max, side = 1.0;
  int found = -1;
  if (bt_shape_) {
    BulletCallback cb(this, &triangles_, a, b, t_max, false);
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

bool MeshShape::intersect_grown(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                                SegmentHit& hit) const noexcept {
  double best = t_max;
  int found = -1;
  GrownHit g;
  if (bt_shape_) {
    BulletCallback cb(this, &triangles_, a, b, t_max, true);
    // Bullet's boxes hold the triangles themselves: sweep a box of half size r.
    const Eigen::Vector3d end = a + t_max * (b - a);
    const btVector3 box(r_, r_, r_);
    bt_shape_->performConvexcast(&cb, btVector3(a.x(), a.y(), a.z()), btVector3(end.x(), end.y(), end.z()), -box,
                                 box);
    best = cb.best;
    found = cb.found;
    g = cb.g;
  } else {
    const Eigen::Vector3d inv = safe_inverse(b - a), u = b - a;
    const double len = u.norm();
    auto leaf = [&](std::uint32_t first, std::uint32_t count, double& t_best) {
      for (std::uint32_t k = first; k < first + count; ++k)
        if (grown_crosses(k, a, u, len, t_best, g)) found = int(k);
    };
    if (prune_) {
      if (!(t_max * len > 0.5 * r_) && slide_misses(a, u, len, t_max)) return false;
      // The tree's boxes are grown by r; a node whose triangles all lie
      // farther than r from the segment is skipped.
      const std::uint32_t start = start_node(a, a + t_max * u);
      // A long segment (a dive toward the HIP) is first searched over its
      // first kFirstReach only: few triangles come that near, so most are
      // rejected at once. A hit well inside that part is the full search's
      // (see first_pass_margin); anything else runs the full search.
      const double first = kFirstReach / len;
      if (first < t_max && t_max * len > 0.5 * r_) {
        best = first;
        tree_.grown_segment_query(a, inv, u, r_, r_ + kPruneMargin, best, leaf, start);
        if (found >= 0 && (first - best) * len > first_pass_margin()) {
          ++first_pass_hits_;
          finish_grown(a, b, best, g, hit);
          return true;
        }
        best = t_max;
        found = -1;
        g = GrownHit{};
      }
      tree_.grown_segment_query(a, inv, u, r_, r_ + kPruneMargin, best, leaf, start);
    } else {
      tree_.segment_query(a, inv, best, leaf);
    }
  }
  if (found < 0) return false;
  finish_grown(a, b, best, g, hit);
  return true;
}

bool MeshShape::slide_misses(const Eigen::Vector3d& a, const Eigen::Vector3d& u, double len,
                             double t_max) const noexcept {
  const Eigen::Vector3d e = a + t_max * u;
  const Eigen::Vector3d lo = a.cwiseMin(e), hi = a.cwiseMax(e);
  StartNode& box = slide_box_;
  if (!((box.lo.array() <= lo.array()).all() && (hi.array() <= box.hi.array()).all())) {
    // A new set around the segment, with room for the next ticks' slides.
    box.lo = lo.array() - kSlideRoom * r_;
    box.hi = hi.array() + kSlideRoom * r_;
    slide_count_ = 0;
    box.node = tree_.leaf_box_query(box.lo, box.hi, [&](std::uint32_t first, std::uint32_t count) {
      if (slide_count_ + count > slide_set_.size()) return false;
      for (std::uint32_t k = first; k < first + count; ++k) slide_set_[slide_count_++] = k;
      return true;
    }) ? 1u : 0u;
  }
  if (box.node == 0) return false;  // too many triangles near: the tree
  GrownHit g;
  for (std::size_t i = 0; i < slide_count_; ++i) {
    double best = t_max;
    if (grown_crosses(slide_set_[i], a, u, len, best, g)) return false;
  }
  ++slide_misses_proved_;
  return true;
}

std::uint32_t MeshShape::start_node(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const noexcept {
  const Eigen::Vector3d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  for (const StartNode& s : starts_)
    if ((s.lo.array() <= lo.array()).all() && (hi.array() <= s.hi.array()).all()) return s.node;
  // A new box around the segment, with room for the next ticks' segments.
  StartNode& s = starts_[next_start_];
  next_start_ ^= 1;
  s.lo = lo.array() - kStartRoom * r_;
  s.hi = hi.array() + kStartRoom * r_;
  s.node = tree_.local_root(s.lo, s.hi, kStartSlack);
  return s.node;
}

bool MeshShape::intersect_near(int feature, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                               SegmentHit& hit) const noexcept {
  if (r_ > 0.0) return intersect_near_grown(feature, a, b, t_max, hit);
  if (feature < 0 || std::size_t(feature) >= near_box_.size()) return intersect(a, b, t_max, hit);
  const std::uint32_t begin = near_begin_[std::size_t(feature)], end = near_begin_[std::size_t(feature) + 1];
  const Eigen::AlignedBox3d& region = near_box_[std::size_t(feature)];
  if (begin == end || !region.contains(a)) return intersect(a, b, t_max, hit);
  // Part of the segment inside the region: [0, t_exit].
  const Eigen::Vector3d u = b - a;
  const double t_exit = region_exit(region, a, u, t_max);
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

bool MeshShape::intersect_near_grown(int feature, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                                     SegmentHit& hit) const noexcept {
  const std::size_t tri = std::size_t(feature) / 2;
  if (feature < 0 || tri >= near_box_.size()) return intersect_grown(a, b, t_max, hit);
  const std::uint32_t begin = near_begin_[tri], end = near_begin_[tri + 1];
  const Eigen::AlignedBox3d& region = near_box_[tri];
  if (begin == end || !region.contains(a)) return intersect_grown(a, b, t_max, hit);
  const Eigen::Vector3d u = b - a;
  const double t_exit = region_exit(region, a, u, t_max);
  // Every grown triangle entered in that part has its grown box meeting the
  // region, so it is listed.
  double best = t_exit;
  int found = -1;
  GrownHit g;
  const double len = u.norm();
  for (std::uint32_t k = begin; k < end; ++k)
    if (grown_crosses(near_[k], a, u, len, best, g)) found = int(near_[k]);
  if (found >= 0) {
    finish_grown(a, b, best, g, hit);
    return true;
  }
  if (t_exit >= t_max) return false;
  return intersect_grown(a, b, t_max, hit);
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
  std::size_t k = std::size_t(feature);
  if (r_ > 0.0) {
    k = std::size_t(feature) / 2;
    if (feature & 1) {
      // A rounded edge or corner: the proxy is still on it.
      Eigen::Vector3d c;
      int region;
      return std::abs(distance(k, p, c, region) - r_) < 1e-8;
    }
  }
  const Triangle& tri = triangles_[k];
  const Eigen::Vector3d w = p - tri.v0;
  const double u = w.dot(tri.du), v = w.dot(tri.dv);
  return u >= -kBaryTol && v >= -kBaryTol && u + v <= 1.0 + kBaryTol;
}

bool MeshShape::nearest(const Eigen::Vector3d& x, double max_d, int hint, int& k, Eigen::Vector3d& c, int& region,
                        double& d, bool any) const noexcept {
  double best2 = max_d * max_d;
  k = -1;
  const bool planes = prune_ && !planes_.empty();
  auto test = [&](std::size_t j, double& b2) noexcept {
    if (any && k >= 0) return;
    if (planes) {
      // Provably not nearer than sqrt(b2) (with a margin, so that a tie the
      // exact distance would break is still measured).
      const double lb = planes_.point_bound(j, x) - kPruneMargin;
      if (lb > 0.0 && lb * lb >= b2) return;
    }
    if (!spheres_.empty()) {
      // Lower bound from the bounding sphere: |x - centre| - radius.
      const Eigen::Vector4d& sp = spheres_[j];
      const double lb = (x - sp.head<3>()).norm() - sp[3];
      if (lb > 0.0 && lb * lb >= b2) return;
    }
    Eigen::Vector3d cj;
    int rj;
    const double dj = distance(j, x, cj, rj);
    if (planes) refresh_plane(j, x, cj, dj);
    if (dj * dj < b2) {
      b2 = dj * dj;
      k = int(j);
      c = cj;
      region = rj;
      d = dj;
    }
  };
  // The neighbourhood list of the hint holds every triangle within r of any
  // point of its region (their boxes are grown by r).
  if (hint >= 0 && max_d <= r_ && triangle_of(hint) < near_box_.size()) {
    const std::size_t h = triangle_of(hint);
    const std::uint32_t begin = near_begin_[h], end = near_begin_[h + 1];
    if (begin != end && near_box_[h].contains(x)) {
      for (std::uint32_t j = begin; j < end; ++j) test(near_[j], best2);
      return k >= 0;
    }
  }
  auto leaf = [&](std::uint32_t first, std::uint32_t count, double& b2) {
    for (std::uint32_t j = first; j < first + count; ++j)
      test(tree_order_.empty() ? std::size_t(j) : std::size_t(tree_order_[j]), b2);
  };
  if (planes) {
    tree_.grown_nearest_query(x, r_, best2, leaf);  // the tree's boxes are grown by r
  } else {
    tree_.nearest_query(x, best2, leaf);
  }
  return k >= 0;
}

bool MeshShape::nearest_on_round(int feature, const Eigen::Vector3d& x, Eigen::Vector3d& point,
                                 Eigen::Vector3d& normal, int& new_feature) const noexcept {
  if (!(r_ > 0.0) || feature < 0 || !(feature & 1)) return false;  // flat: the face's plane holds it
  int k, region;
  Eigen::Vector3d c;
  double d;
  if (!nearest(x, r_, feature, k, c, region, d) || d < 1e-12) return false;
  SegmentHit h;
  grown_surface(std::size_t(k), x, c, region, d, h);
  // The point is on the grown mesh only if no other triangle is nearer than
  // r to it (else it lies inside their grown region: a concave fold).
  int k2, region2;
  Eigen::Vector3d c2;
  double d2;
  if (nearest(h.point, r_ * (1.0 - 1e-9), feature, k2, c2, region2, d2, true)) return false;
  point = h.point;
  normal = h.normal;
  new_feature = h.feature;
  return true;
}

bool MeshShape::contains(const Eigen::Vector3d& x) const noexcept {
  if (!closed_) return false;
  int k, region;
  Eigen::Vector3d c;
  double d;
  if (!nearest(x, kInf, -1, k, c, region, d)) return false;
  const std::size_t kk = std::size_t(k);
  Eigen::Vector3d pseudo;
  if (region == 0) {
    pseudo = triangles_[kk].n;
  } else if (region <= 3) {
    pseudo = edge_normals_[std::size_t(tri_edges_[kk][std::size_t(region - 1)])];
  } else {
    pseudo = vertex_normals_[std::size_t(tri_vertices_[kk][std::size_t(region - 4)])];
  }
  return orientation_ * (x - c).dot(pseudo) < 0.0;
}

constexpr int kMaxPushSteps = 4;

bool MeshShape::start_inside(const Eigen::Vector3d& p, SegmentHit& hit) const noexcept {
  if (!closed_ && !(r_ > 0.0)) return false;  // an open sheet of zero thickness has no inside
  int k, region;
  Eigen::Vector3d c;
  double d;
  if (!nearest(p, kInf, -1, k, c, region, d)) return false;
  const bool inside = contains(p);
  if (!inside && !(d < r_)) return false;
  const std::size_t kk = std::size_t(k);
  const Triangle& tri = triangles_[kk];
  Eigen::Vector3d n;
  if (inside) {
    // Out through the nearest surface point (outward).
    n = region == 0 || !(d > 1e-12) ? Eigen::Vector3d(orientation_ * tri.n) : Eigen::Vector3d((c - p) / d);
  } else if (region == 0 || !(d > 1e-12)) {
    n = tri.n.dot(p) - tri.d >= 0.0 ? tri.n : Eigen::Vector3d(-tri.n);
  } else {
    n = (p - c) / d;
  }
  hit.t = 0.0;
  hit.normal = n;
  hit.point = c + r_ * n;
  hit.feature = feature_of(kk, region);
  // In a concave fold the point r off the nearest triangle can still be
  // within r of a neighbour: push off that one too, until clear (a fold of
  // two or three faces needs as many steps).
  for (int step = 0; step < kMaxPushSteps && r_ > 0.0; ++step) {
    if (!nearest(hit.point, r_ * (1.0 - 1e-9), -1, k, c, region, d) || !(d > 1e-12)) break;
    hit.normal = (hit.point - c) / d;
    hit.point = c + r_ * hit.normal;
    hit.feature = feature_of(std::size_t(k), region);
  }
  return true;
}

}  // namespace haptic::plugins::bullet
