#include "plane_shape.hpp"

namespace haptic::plugins::bullet {

PlaneShape::PlaneShape(const Eigen::Vector3d& normal_world, const Eigen::Vector3d& point_world_m,
                       double probe_radius_m)
    : n_(normal_world.normalized()), d_(n_.dot(point_world_m) + probe_radius_m) {}

bool PlaneShape::intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                           SegmentHit& hit) const noexcept {
  const double s0 = n_.dot(a) - d_;  // signed heights above the grown surface
  const double s1 = n_.dot(b) - d_;
  double t;
  if (s0 < 0.0) {
    t = 0.0;  // started inside: leave by the shortest way
  } else if (s1 < 0.0) {
    t = s0 / (s0 - s1);
  } else {
    return false;
  }
  if (t >= t_max) return false;
  hit.t = t;
  const Eigen::Vector3d x = a + t * (b - a);
  hit.point = x - (n_.dot(x) - d_) * n_;  // exactly on the surface
  hit.normal = n_;
  hit.feature = 0;
  return true;
}

}  // namespace haptic::plugins::bullet
