#pragma once
// The convex hull of a point set, as the intersection of its face
// half-spaces n_i . x <= d_i (world frame). The hull's faces come from
// Bullet's btConvexHullComputer. Feature = face index.
//
// With a probe radius r > 0 the hull is grown into every point within r of
// it: offset faces (flat, feature = face index), and the rounded edges and
// corners (one round feature, face_count()). Entry and nearest points use the
// exact distance to the hull (min over the faces the point lies over and
// over the edges), grown_entry.hpp.
#include <vector>

#include "pose.hpp"
#include "shape.hpp"

namespace haptic::plugins::bullet {

class ConvexHullShape final : public Shape {
 public:
  // Throws std::invalid_argument when the points span no volume.
  ConvexHullShape(const Pose& pose, const std::vector<Eigen::Vector3d>& points_m, double probe_radius_m = 0.0);

  bool intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                 SegmentHit& hit) const noexcept override;
  bool supports(int feature, const Eigen::Vector3d& p) const noexcept override;
  bool nearest_on_round(int feature, const Eigen::Vector3d& x, Eigen::Vector3d& point,
                        Eigen::Vector3d& normal, int& new_feature) const noexcept override;

  std::size_t face_count() const noexcept { return normals_.size(); }
  // Exact distance from x to the (ungrown) hull, 0 inside; c = nearest point,
  // face = the face it lies inside, or -1 on an edge or corner.
  double distance(const Eigen::Vector3d& x, Eigen::Vector3d& c, int& face) const noexcept;

 private:
  bool intersect_grown(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                       SegmentHit& hit) const noexcept;
  // Whether y (in the plane of face f) lies within the face polygon.
  bool in_face(std::size_t f, const Eigen::Vector3d& y, double tol) const noexcept;
  // The grown surface point of a point x within r of the hull (or inside it):
  // nearest point on the grown surface, its normal and feature.
  void grown_nearest(const Eigen::Vector3d& x, SegmentHit& hit) const noexcept;

  std::vector<Eigen::Vector3d> normals_;  // unit, outward, world
  std::vector<double> offsets_;           // n . x = d on the face
  // Face polygons: in-plane outward edge normals m and offsets e (inside:
  // m . y <= e), face f owning [edge_begin_[f], edge_begin_[f + 1]).
  std::vector<Eigen::Vector3d> edge_normals_;
  std::vector<double> edge_offsets_;
  std::vector<std::size_t> edge_begin_;
  // Each hull edge once: start point and edge vector.
  std::vector<Eigen::Vector3d> seg_start_, seg_dir_;
  double r_ = 0.0;  // probe radius, m
};

}  // namespace haptic::plugins::bullet
