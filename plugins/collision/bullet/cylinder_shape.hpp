#pragma once
// A cylinder along the object's y axis, infinite by default. Finite ones
// have flat caps (features: 0 side, 1 top cap +y, 2 bottom cap -y).
#include "pose.hpp"
#include "shape.hpp"

namespace haptic::plugins::bullet {

class CylinderShape final : public Shape {
 public:
  // `half_length_m` may be infinity. A probe radius is only accepted for an
  // infinite cylinder (the factory refuses the rounded rim of a finite one).
  CylinderShape(const Pose& pose, double radius_m, double half_length_m, double probe_radius_m);

  bool intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                 SegmentHit& hit) const noexcept override;
  bool supports(int feature, const Eigen::Vector3d& p) const noexcept override;
  bool nearest_on_round(int feature, const Eigen::Vector3d& x, Eigen::Vector3d& point,
                        Eigen::Vector3d& normal, int& new_feature) const noexcept override;

 private:
  void fill(const Eigen::Vector3d& local, int feature, SegmentHit& hit) const noexcept;

  Pose pose_;
  double rho_;          // grown radius, m
  double half_length_;  // m, may be infinite
};

}  // namespace haptic::plugins::bullet
