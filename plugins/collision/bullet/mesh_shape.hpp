#pragma once
// A triangle mesh (world frame after pose and scale), two-sided so that open
// sheets hold the proxy from either side. Feature = triangle index. First-hit
// segment queries run down an AABB tree: the plugin's own (default) or
// Bullet's quantized BVH (btBvhTriangleMeshShape::performRaycast).
#include <memory>
#include <vector>

#include "aabb_tree.hpp"
#include "mesh_loader.hpp"
#include "pose.hpp"
#include "shape.hpp"

class btTriangleIndexVertexArray;
class btBvhTriangleMeshShape;

namespace haptic::plugins::bullet {

class MeshShape final : public Shape {
 public:
  MeshShape(const Pose& pose, const MeshData& mesh, double scale, bool bullet_tree);
  ~MeshShape() override;

  bool intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                 SegmentHit& hit) const noexcept override;
  bool intersect_near(int feature, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                      SegmentHit& hit) const noexcept override;
  bool supports(int feature, const Eigen::Vector3d& p) const noexcept override;
  bool convex() const noexcept override { return false; }
  long long triangle_count() const noexcept override { return (long long)(triangles_.size()); }

  // Precomputed triangle: plane n . x = d and the dual edge vectors that give
  // barycentric coordinates u = (x - v0) . du, v = (x - v0) . dv.
  struct Triangle {
    Eigen::Vector3d v0, n, du, dv;
    double d;
  };

  // The segment a -> b against one triangle (two-sided): entry t < best.
  static bool crosses(const Triangle& tri, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      double& best, double& side) noexcept;

 private:
  bool finish(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double best, double side, int found,
              SegmentHit& hit) const noexcept;

  std::vector<Triangle> triangles_;  // in tree order for the own tree
  // Neighbourhood of each triangle (own tree only): its box grown by kNear,
  // and every triangle whose box meets that region (CSR lists; an empty
  // list = too many, use the tree). A segment inside the region can only
  // cross triangles of the list.
  std::vector<Eigen::AlignedBox3d> near_box_;
  std::vector<std::uint32_t> near_begin_;
  std::vector<std::uint32_t> near_;
  AabbTree tree_;
  // Bullet's tree: triangles_ stay in file order, indexed by Bullet.
  std::vector<double> bt_vertices_;
  std::vector<int> bt_indices_;
  std::unique_ptr<btTriangleIndexVertexArray> bt_array_;
  std::unique_ptr<btBvhTriangleMeshShape> bt_shape_;
};

}  // namespace haptic::plugins::bullet
