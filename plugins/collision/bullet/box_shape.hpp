#pragma once
// A box (half extents e, object frame), grown by the probe radius into a
// rounded box. Features: 0..5 the faces (axis = f / 2, + side when f is even),
// 6 a rounded edge or corner (probe radius > 0 only).
#include "pose.hpp"
#include "shape.hpp"

namespace haptic::plugins::bullet {

class BoxShape final : public Shape {
 public:
  BoxShape(const Pose& pose, const Eigen::Vector3d& half_extents_m, double probe_radius_m);

  bool intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                 SegmentHit& hit) const noexcept override;
  bool supports(int feature, const Eigen::Vector3d& p) const noexcept override;
  bool nearest_on_round(int feature, const Eigen::Vector3d& x, Eigen::Vector3d& point,
                        Eigen::Vector3d& normal, int& new_feature) const noexcept override;

  static constexpr int kRounded = 6;

 private:
  // Surface point, normal and feature of a local point on or near the
  // grown surface: snapped to the face or to the rounded edge.
  void snap(const Eigen::Vector3d& local, int face, SegmentHit& hit) const noexcept;

  Pose pose_;
  Eigen::Vector3d e_;  // half extents of the core box, m
  double r_;           // probe radius, m
};

}  // namespace haptic::plugins::bullet
