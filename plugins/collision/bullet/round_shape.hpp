#pragma once
// Sphere and capsule: a core segment along the object's y axis (a point for
// a sphere) grown by radius + probe radius. The nearest surface point of any
// inside point is exact (radial from the core), so the proxy lands on it.
#include "pose.hpp"
#include "shape.hpp"

namespace haptic::plugins::bullet {

class RoundShape final : public Shape {
 public:
  // `half_length_m` = 0 for a sphere; capsule: half the cylindrical part.
  RoundShape(const Pose& pose, double radius_m, double half_length_m, double probe_radius_m);

  bool intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                 SegmentHit& hit) const noexcept override;
  bool supports(int feature, const Eigen::Vector3d& p) const noexcept override;
  bool nearest_on_round(int feature, const Eigen::Vector3d& x, Eigen::Vector3d& point,
                        Eigen::Vector3d& normal, int& new_feature) const noexcept override;

 private:
  Eigen::Vector3d core_point(const Eigen::Vector3d& local) const noexcept {
    return {0.0, std::clamp(local.y(), -half_length_, half_length_), 0.0};
  }
  // Surface point and normal (world) of the direction from the core to `local`.
  void surface(const Eigen::Vector3d& local, Eigen::Vector3d& point, Eigen::Vector3d& normal) const noexcept;

  Pose pose_;
  double rho_;          // grown radius, m
  double half_length_;  // m
};

}  // namespace haptic::plugins::bullet
