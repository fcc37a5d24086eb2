#pragma once
// A cylinder along the object's y axis, infinite by default. Finite ones
// have flat caps (features: 0 side, 1 top cap +y, 2 bottom cap -y). With a
// probe radius r > 0 a finite cylinder is grown into every point within r
// of it: the side at radius R + r, the caps offset by r and the rounded rims
// (feature 3, a quarter torus of radii R and r); entry by the exact
// distance to the cylinder (grown_entry.hpp).
#include <cmath>

#include "pose.hpp"
#include "shape.hpp"

namespace haptic::plugins::bullet {

class CylinderShape final : public Shape {
 public:
  // `half_length_m` may be infinity.
  CylinderShape(const Pose& pose, double radius_m, double half_length_m, double probe_radius_m);

  bool intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                 SegmentHit& hit) const noexcept override;
  bool supports(int feature, const Eigen::Vector3d& p) const noexcept override;
  bool nearest_on_round(int feature, const Eigen::Vector3d& x, Eigen::Vector3d& point,
                        Eigen::Vector3d& normal, int& new_feature) const noexcept override;

 private:
  void fill(const Eigen::Vector3d& local, int feature, SegmentHit& hit) const noexcept;
  // Finite and grown (r > 0):
  bool grown() const noexcept { return r_ > 0.0 && std::isfinite(half_length_); }
  // Exact distance from a local point to the solid cylinder (0 inside); c =
  // nearest point, region 0 side, 1 top cap, 2 bottom cap, 3 rim, -1 inside.
  double core_distance(const Eigen::Vector3d& l, Eigen::Vector3d& c, int& region) const noexcept;
  // Nearest grown-surface point (world) of a local point within r of the
  // cylinder or inside it.
  void grown_nearest(const Eigen::Vector3d& l, SegmentHit& hit) const noexcept;
  bool intersect_grown(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                       SegmentHit& hit) const noexcept;

  Pose pose_;
  double rho_;          // grown radius, m
  double half_length_;  // m, may be infinite
  double R_;            // radius of the cylinder itself, m
  double r_;            // probe radius, m
};

}  // namespace haptic::plugins::bullet
