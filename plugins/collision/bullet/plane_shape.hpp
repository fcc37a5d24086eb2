#pragma once
// An infinite plane: the half-space below it is solid.
#include "shape.hpp"

namespace haptic::plugins::bullet {

class PlaneShape final : public Shape {
 public:
  // `normal_world` need not be unit; the surface passes through `point_world_m`
  // and is grown by `probe_radius_m`.
  PlaneShape(const Eigen::Vector3d& normal_world, const Eigen::Vector3d& point_world_m,
             double probe_radius_m);

  bool intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                 SegmentHit& hit) const noexcept override;
  bool supports(int, const Eigen::Vector3d&) const noexcept override { return true; }

  const Eigen::Vector3d& normal() const noexcept { return n_; }
  double offset() const noexcept { return d_; }

 private:
  Eigen::Vector3d n_;  // unit, out of the solid
  double d_;           // grown surface: n . x = d
};

}  // namespace haptic::plugins::bullet
