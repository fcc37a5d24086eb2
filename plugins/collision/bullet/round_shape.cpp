#include "round_shape.hpp"

#include <algorithm>

#include "segment_entry.hpp"

namespace haptic::plugins::bullet {

RoundShape::RoundShape(const Pose& pose, double radius_m, double half_length_m, double probe_radius_m)
    : pose_(pose), rho_(radius_m + probe_radius_m), half_length_(half_length_m) {
  const Eigen::Vector3d axis = pose_.rotation.col(1) * half_length_;
  const Eigen::Vector3d ext = axis.cwiseAbs() + Eigen::Vector3d::Constant(rho_);
  bounds_.min = pose_.position_m - ext;
  bounds_.max = pose_.position_m + ext;
  bounds_.unbounded = false;
}

void RoundShape::surface(const Eigen::Vector3d& local, Eigen::Vector3d& point,
                         Eigen::Vector3d& normal) const noexcept {
  const Eigen::Vector3d c = core_point(local);
  Eigen::Vector3d v = local - c;
  const double len = v.norm();
  // On the core itself every direction is nearest; pick one off the axis.
  v = len > 1e-15 ? Eigen::Vector3d(v / len) : Eigen::Vector3d::UnitX();
  point = pose_.to_world(c + rho_ * v);
  normal = pose_.dir_to_world(v);
}

bool RoundShape::intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                           SegmentHit& hit) const noexcept {
  const Eigen::Vector3d la = pose_.to_local(a);
  if ((la - core_point(la)).squaredNorm() < rho_ * rho_) {
    hit.t = 0.0;
    surface(la, hit.point, hit.normal);
    hit.feature = 0;
    return true;
  }
  const Eigen::Vector3d u = pose_.to_local(b) - la;
  double t;
  bool found;
  if (half_length_ > 0.0) {
    found = enter_capsule(la, u, {0.0, -half_length_, 0.0}, {0.0, half_length_, 0.0}, rho_, t_max, t);
  } else {
    found = enter_ball(la, u, Eigen::Vector3d::Zero(), rho_, t_max, t);
  }
  if (!found) return false;
  hit.t = t;
  surface(la + t * u, hit.point, hit.normal);
  hit.feature = 0;
  return true;
}

bool RoundShape::supports(int, const Eigen::Vector3d& p) const noexcept {
  const Eigen::Vector3d l = pose_.to_local(p);
  return std::abs((l - core_point(l)).norm() - rho_) < 1e-8;
}

bool RoundShape::nearest_on_round(int, const Eigen::Vector3d& x, Eigen::Vector3d& point,
                                  Eigen::Vector3d& normal, int& new_feature) const noexcept {
  const Eigen::Vector3d l = pose_.to_local(x);
  const double dist = (l - core_point(l)).norm();
  if (dist >= rho_ || dist < 1e-12) return false;
  surface(l, point, normal);
  new_feature = 0;
  return true;
}

}  // namespace haptic::plugins::bullet
