#pragma once
// The convex hull of a point set, as the intersection of its face
// half-spaces n_i . x <= d_i (world frame). The hull's faces come from
// Bullet's btConvexHullComputer. Feature = face index.
#include <vector>

#include "pose.hpp"
#include "shape.hpp"

namespace haptic::plugins::bullet {

class ConvexHullShape final : public Shape {
 public:
  // Throws std::invalid_argument when the points span no volume.
  ConvexHullShape(const Pose& pose, const std::vector<Eigen::Vector3d>& points_m);

  bool intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                 SegmentHit& hit) const noexcept override;
  bool supports(int feature, const Eigen::Vector3d& p) const noexcept override;

  std::size_t face_count() const noexcept { return normals_.size(); }

 private:
  std::vector<Eigen::Vector3d> normals_;  // unit, outward, world
  std::vector<double> offsets_;           // n . x = d on the face
};

}  // namespace haptic::plugins::bullet
