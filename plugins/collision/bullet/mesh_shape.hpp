#pragma once
// A triangle mesh (world frame after pose and scale), two-sided so that open
// sheets hold the proxy from either side. First-hit segment queries run down
// an AABB tree: the plugin's own (default) or Bullet's quantized BVH
// (btBvhTriangleMeshShape::performRaycast / performConvexcast).
//
// With a probe radius r > 0 every triangle is grown into the set of points
// within r of it (two offset faces, three edge cylinders, three vertex
// spheres); a segment enters it where its exact distance to the triangle
// reaches r (grown_entry.hpp). Features: r = 0, the triangle index; r > 0,
// 2 * triangle + 0 for its offset faces (flat) or + 1 for its rounded edges
// and corners.
//
// A closed mesh (every edge shared by two triangles, consistently wound,
// vertices welded by position) also knows its inside, from the nearest
// triangle's angle-weighted pseudo-normal: a proxy that starts inside (after
// a reset) is pushed out through the nearest surface point. Open meshes have
// no inside.
#include <array>
#include <memory>
#include <vector>

#include "aabb_tree.hpp"
#include "mesh_loader.hpp"
#include "pose.hpp"
#include "separating_planes.hpp"
#include "shape.hpp"

class btTriangleIndexVertexArray;
class btBvhTriangleMeshShape;

namespace haptic::plugins::bullet {

class MeshShape final : public Shape {
 public:
  MeshShape(const Pose& pose, const MeshData& mesh, double scale, bool bullet_tree, double probe_radius_m = 0.0);
  ~MeshShape() override;

  bool intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                 SegmentHit& hit) const noexcept override;
  bool intersect_near(int feature, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                      SegmentHit& hit) const noexcept override;
  bool supports(int feature, const Eigen::Vector3d& p) const noexcept override;
  bool nearest_on_round(int feature, const Eigen::Vector3d& x, Eigen::Vector3d& point, Eigen::Vector3d& normal,
                        int& new_feature) const noexcept override;
  bool start_inside(const Eigen::Vector3d& p, SegmentHit& hit) const noexcept override;
  bool convex() const noexcept override { return false; }
  long long triangle_count() const noexcept override { return (long long)(triangles_.size()); }

  // Tests: false searches without the sphere probe's pruning (separating
  // planes, core boxes), to compare results; both give the same ones.
  void set_pruning(bool on) noexcept { prune_ = on; }

  // Whether the mesh is closed (watertight and consistently wound).
  bool closed() const noexcept { return closed_; }
  // For a closed mesh: whether x is inside (false for open meshes).
  bool contains(const Eigen::Vector3d& x) const noexcept;

  // Precomputed triangle: plane n . x = d and the dual edge vectors that give
  // barycentric coordinates u = (x - v0) . du, v = (x - v0) . dv.
  struct Triangle {
    Eigen::Vector3d v0, n, du, dv;
    double d;
  };

  // The segment a -> b against one triangle (two-sided): entry t < best.
  static bool crosses(const Triangle& tri, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      double& best, double& side) noexcept;

  // Best entry into the grown triangles so far (r > 0).
  struct GrownHit {
    int k = -1;                                   // triangle
    Eigen::Vector3d c = Eigen::Vector3d::Zero();  // nearest point of the triangle at the entry
  };
  // The segment a + t u (len = |u|) against triangle k grown by r: entry t < best.
  bool grown_crosses(std::size_t k, const Eigen::Vector3d& a, const Eigen::Vector3d& u, double len, double& best,
                     GrownHit& h) const noexcept {
    // Out of reach along the whole segment: the exact test would reject it too.
    if (prune_ && planes_.segment_bound(k, a, u, best) > r_ + kPruneMargin) return false;
    return grown_crosses_near(k, a, u, len, best, h);
  }

  // m: a separating plane or a core box rejects only beyond r + this: well
  // above kEntryTol (how far outside the grown surface an entry is accepted,
  // 1e-13 m) and the rounding of their dot products (< 1e-14 m for a mesh
  // within 100 m).
  static constexpr double kPruneMargin = 1e-10;

  // m: the first part of a long tree search (intersect_grown), far beyond
  // first_pass_margin() and the gap a sliding proxy opens over the next
  // face (d^2 / 2R: 0.06 um for 80 um on a 5 cm sphere).
  static constexpr double kFirstReach = 1e-5;
  // m: how far an entry t can lie before the bound t_max and still be
  // rejected at it: the Newton and lower-bound tests reject up to
  // kEntryTol (1e-13 m) before it, plus the rounding of the distances.
  static constexpr double kTieWindow = 2e-13;
  // Tests: how many tree searches the first pass answered, and how many
  // slides the set near them proved free.
  std::size_t first_pass_hits() const noexcept { return first_pass_hits_; }
  std::size_t slide_misses_proved() const noexcept { return slide_misses_proved_; }

 private:
  // grown_crosses past the separating-plane rejection (renews the plane).
  bool grown_crosses_near(std::size_t k, const Eigen::Vector3d& a, const Eigen::Vector3d& u, double len,
                          double& best, GrownHit& h) const noexcept;
  // grown_crosses without the separating-plane rejection; `measured` says
  // whether it computed an exact distance (which then renewed the plane).
  bool grown_crosses_exact(std::size_t k, const Eigen::Vector3d& a, const Eigen::Vector3d& u, double len,
                           double& best, GrownHit& h, bool& measured) const noexcept;
  // Renews triangle k's separating plane from x, its nearest point c and d = |x - c|.
  void refresh_plane(std::size_t k, const Eigen::Vector3d& x, const Eigen::Vector3d& c, double d) const noexcept {
    planes_.refresh(k, x, c, d, triangles_[k].v0, edges_[k][0], edges_[k][1]);
  }
  // Nearest point c of triangle k to x and its distance; region 0 = inside
  // the face, 1..3 = on edge region - 1 (edge j joins corners j, j + 1),
  // 4..6 = at corner region - 4.
  double distance(std::size_t k, const Eigen::Vector3d& x, Eigen::Vector3d& c, int& region) const noexcept;
  // Nearest triangle to x closer than max_d (m): false if none. `hint` = a
  // feature near x (its neighbourhood list is used when it covers the ball).
  // With `any`, stops at the first triangle closer than max_d.
  bool nearest(const Eigen::Vector3d& x, double max_d, int hint, int& k, Eigen::Vector3d& c, int& region,
               double& d, bool any = false) const noexcept;
  // Kept out of line so the point-probe paths stay as small as before.
  [[gnu::noinline]] bool intersect_grown(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                                         SegmentHit& hit) const noexcept;
  [[gnu::noinline]] bool intersect_near_grown(int feature, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                              double t_max, SegmentHit& hit) const noexcept;
  bool finish(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double best, double side, int found,
              SegmentHit& hit) const noexcept;
  void finish_grown(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t, const GrownHit& g,
                    SegmentHit& hit) const noexcept;
  // Surface point and normal of the grown mesh for the nearest point c of
  // triangle k to x, seen from x (outside the core).
  void grown_surface(std::size_t k, const Eigen::Vector3d& x, const Eigen::Vector3d& c, int region, double d,
                     SegmentHit& hit) const noexcept;
  int feature_of(std::size_t k, int region) const noexcept {
    return r_ > 0.0 ? int(2 * k) + (region == 0 ? 0 : 1) : int(k);
  }
  std::size_t triangle_of(int feature) const noexcept {
    return r_ > 0.0 ? std::size_t(feature) / 2 : std::size_t(feature);
  }

  double r_ = 0.0;                   // probe radius, m
  std::vector<Triangle> triangles_;  // in tree order for the own tree
  // Edge vectors e1 = v1 - v0, e2 = v2 - v0 (same order as triangles_).
  std::vector<std::array<Eigen::Vector3d, 2>> edges_;
  // Bounding sphere of each triangle (centre, radius; same order): cheap
  // rejection before the exact distance in nearest-point queries. Empty for
  // r = 0 with the own tree (then nearest points are only for a reset).
  std::vector<Eigen::Vector4d> spheres_;
  // Heights of each triangle over its edges 0 (v0 v1), 1 (v1 v2), 2 (v2 v0):
  // the in-plane distance beyond an edge line is -barycentric * height
  // (r > 0 only).
  std::vector<std::array<double, 3>> heights_;
  // r > 0: each triangle's last separating plane (see separating_planes.hpp);
  // renewed by const queries, preallocated.
  mutable SeparatingPlanes planes_;
  // r > 0, own tree: where the tree queries of segments inside a box start
  // (AabbTree::local_root), for the last two boxes (the proxy's slides and
  // its dives toward the HIP).
  struct StartNode {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1.0), hi = Eigen::Vector3d::Constant(-1.0);  // empty
    std::uint32_t node = 0;
  };
  mutable StartNode starts_[2];
  mutable int next_start_ = 0;
  std::uint32_t start_node(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const noexcept;
  // r > 0, own tree: every triangle of the leaves whose boxes meet a box
  // around the last slides (at most kMaxSlideSet, else none), to prove that
  // a slide enters nothing (slide_misses).
  mutable StartNode slide_box_;  // its box; node = 1 if the set is complete
  mutable std::vector<std::uint32_t> slide_set_;
  mutable std::size_t slide_count_ = 0;
  mutable std::size_t slide_misses_proved_ = 0;
  // Whether a + t u, t in [0, t_max), surely enters no grown triangle: each
  // one that could (its grown box meets the segment's box) is in the set
  // and rejects the segment under the bound t_max. Then the tree search
  // finds nothing either (nothing lowers its bound, and a triangle rejected
  // under t_max is rejected under it); false: search the tree.
  bool slide_misses(const Eigen::Vector3d& a, const Eigen::Vector3d& u, double len, double t_max) const noexcept;
  bool prune_ = true;
  // m: a first pass over [0, b) (the full search starts at t_max > b) gives
  // the full search's hit when that hit lies deeper than this before b.
  // Both searches visit the same triangles in the same order and take the
  // same decisions, except near their bounds: a triangle entered at t is
  // accepted under every bound above t + kTieWindow / len and rejected
  // under every bound at or below t, and acceptance only grows with the
  // bound. Until both have accepted one same triangle (after which they
  // agree), each triangle that only one of them accepts lowers the smaller
  // of their two bounds by at most one kTieWindow; the first pass's hit W,
  // accepted there, is accepted by both as long as that smaller bound stays
  // above t_W + kTieWindow / len, which holds for every triangle count
  // below this margin / kTieWindow.
  double first_pass_margin() const noexcept { return double(triangles_.size() + 3) * kTieWindow; }
  mutable std::size_t first_pass_hits_ = 0;
  // Neighbourhood of each triangle (own tree only): its box grown by r and a
  // margin, and every triangle whose (grown) box meets that region (CSR
  // lists; an empty list = too many, use the tree). A segment inside the
  // region can only enter triangles of the list.
  std::vector<Eigen::AlignedBox3d> near_box_;
  std::vector<std::uint32_t> near_begin_;
  std::vector<std::uint32_t> near_;
  // Own tree over the (grown) triangle boxes; with Bullet's tree it is kept
  // for nearest-point queries only, leaf item i being triangle tree_order_[i].
  AabbTree tree_;
  std::vector<int> tree_order_;
  // Closed meshes: pseudo-normals (outward = orientation_ * winding normal).
  bool closed_ = false;
  double orientation_ = 1.0;
  std::vector<std::array<int, 3>> tri_vertices_, tri_edges_;  // same order as triangles_
  std::vector<Eigen::Vector3d> vertex_normals_, edge_normals_;
  // Bullet's tree: triangles_ stay in file order, indexed by Bullet.
  std::vector<double> bt_vertices_;
  std::vector<int> bt_indices_;
  std::unique_ptr<btTriangleIndexVertexArray> bt_array_;
  std::unique_ptr<btBvhTriangleMeshShape> bt_shape_;
};

}  // namespace haptic::plugins::bullet
