#include "cylinder_shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "grown_entry.hpp"

namespace haptic::plugins::bullet {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

CylinderShape::CylinderShape(const Pose& pose, double radius_m, double half_length_m,
                             double probe_radius_m)
    : pose_(pose),
      rho_(radius_m + probe_radius_m),
      half_length_(half_length_m),
      R_(radius_m),
      r_(probe_radius_m) {
  if (std::isfinite(half_length_)) {
    // Bounds of the two cap discs.
    const Eigen::Vector3d axis = pose_.rotation.col(1);
    Eigen::Vector3d ext;
    for (int i = 0; i < 3; ++i)
      ext[i] = std::abs(axis[i]) * (half_length_ + r_) + rho_ * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
    ext += Eigen::Vector3d::Constant(1e-9);
    bounds_.min = pose_.position_m - ext;
    bounds_.max = pose_.position_m + ext;
    bounds_.unbounded = false;
  }
}

void CylinderShape::fill(const Eigen::Vector3d& l, int feature, SegmentHit& hit) const noexcept {
  Eigen::Vector3d p = l, n;
  if (feature == 0) {
    const double r = std::hypot(l.x(), l.z());
    const double cx = r > 1e-15 ? l.x() / r : 1.0, cz = r > 1e-15 ? l.z() / r : 0.0;
    p.x() = rho_ * cx;
    p.z() = rho_ * cz;
    n = {cx, 0.0, cz};
  } else {
    const double s = feature == 1 ? 1.0 : -1.0;
    p.y() = s * half_length_;
    n = {0.0, s, 0.0};
  }
  hit.point = pose_.to_world(p);
  hit.normal = pose_.dir_to_world(n);
  hit.feature = feature;
}

double CylinderShape::core_distance(const Eigen::Vector3d& l, Eigen::Vector3d& c, int& region) const noexcept {
  const double rho = std::hypot(l.x(), l.z());
  const bool in_r = rho <= R_, in_y = std::abs(l.y()) <= half_length_;
  const double k = in_r ? 1.0 : R_ / rho;
  c = {k * l.x(), std::clamp(l.y(), -half_length_, half_length_), k * l.z()};
  if (in_r && in_y) {
    region = -1;
    return 0.0;
  }
  region = in_y ? 0 : (in_r ? (l.y() > 0.0 ? 1 : 2) : 3);
  return (l - c).norm();
}

void CylinderShape::grown_nearest(const Eigen::Vector3d& l, SegmentHit& hit) const noexcept {
  Eigen::Vector3d c;
  int region;
  const double d = core_distance(l, c, region);
  const double rho = std::hypot(l.x(), l.z());
  const Eigen::Vector3d radial =
      rho > 1e-15 ? Eigen::Vector3d(l.x() / rho, 0.0, l.z() / rho) : Eigen::Vector3d::UnitX();
  if (region < 0 || !(d > 1e-15)) {
    // Inside the cylinder itself: out through the nearest of side and caps.
    region = R_ - rho <= half_length_ - std::abs(l.y()) ? 0 : (l.y() >= 0.0 ? 1 : 2);
    c = region == 0 ? Eigen::Vector3d(R_ * radial + l.y() * Eigen::Vector3d::UnitY())
                    : Eigen::Vector3d(l.x(), region == 1 ? half_length_ : -half_length_, l.z());
  }
  Eigen::Vector3d n;
  if (region == 0) {
    n = radial;
  } else if (region == 1 || region == 2) {
    n = {0.0, region == 1 ? 1.0 : -1.0, 0.0};
  } else {
    n = (l - c) / d;  // the rim: from the nearest rim point
  }
  hit.point = pose_.to_world(c + r_ * n);
  hit.normal = pose_.dir_to_world(n);
  hit.feature = region;
}

bool CylinderShape::intersect_grown(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                                    SegmentHit& hit) const noexcept {
  const Eigen::Vector3d la = pose_.to_local(a);
  Eigen::Vector3d c;
  int region;
  if (core_distance(la, c, region) < r_) {  // started inside: the nearest surface point
    hit.t = 0.0;
    grown_nearest(la, hit);
    return true;
  }
  const Eigen::Vector3d u = pose_.to_local(b) - la;
  // Clip to the slab |y| <= h + r that holds the grown cylinder.
  const double hy = half_length_ + r_;
  double t0 = 0.0;
  if (u.y() != 0.0) {
    double ta = (-hy - la.y()) / u.y(), tb = (hy - la.y()) / u.y();
    if (ta > tb) std::swap(ta, tb);
    if (tb < 0.0) return false;
    t0 = std::max(0.0, ta);
  } else if (std::abs(la.y()) > hy) {
    return false;
  }
  if (t0 >= t_max) return false;
  auto dist = [&](const Eigen::Vector3d& x, Eigen::Vector3d& ck) noexcept {
    int rg;
    return core_distance(x, ck, rg);
  };
  double t;
  if (!grown_entry(dist, la, u, r_, t0, t_max, t, c)) return false;
  hit.t = t;
  grown_nearest(la + t * u, hit);
  return true;
}

bool CylinderShape::intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                              SegmentHit& hit) const noexcept {
  if (grown()) return intersect_grown(a, b, t_max, hit);
  const Eigen::Vector3d la = pose_.to_local(a);
  const double r2 = la.x() * la.x() + la.z() * la.z();
  if (r2 < rho_ * rho_ && std::abs(la.y()) < half_length_) {
    // Started inside: leave through the nearest face.
    const double side = rho_ - std::sqrt(r2);
    const double cap = half_length_ - std::abs(la.y());
    hit.t = 0.0;
    fill(la, side <= cap ? 0 : (la.y() >= 0.0 ? 1 : 2), hit);
    return true;
  }
  const Eigen::Vector3d u = pose_.to_local(b) - la;
  // Parameter interval inside the infinite tube ...
  double t0 = -kInf, t1 = kInf;
  const double A = u.x() * u.x() + u.z() * u.z();
  const double B = la.x() * u.x() + la.z() * u.z();
  const double C = r2 - rho_ * rho_;
  if (A > 0.0) {
    const double disc = B * B - A * C;
    if (disc < 0.0) return false;
    const double sq = std::sqrt(disc);
    // Stable roots of A t^2 + 2 B t + C = 0.
    const double q = B >= 0.0 ? -(B + sq) : -(B - sq);
    double ra = q / A, rb = q != 0.0 ? C / q : ra;
    if (ra > rb) std::swap(ra, rb);
    t0 = ra;
    t1 = rb;
  } else if (C >= 0.0) {
    return false;
  }
  // ... and between the cap planes.
  double s0 = -kInf, s1 = kInf;
  if (std::isfinite(half_length_)) {
    if (u.y() != 0.0) {
      s0 = (-half_length_ - la.y()) / u.y();
      s1 = (half_length_ - la.y()) / u.y();
      if (s0 > s1) std::swap(s0, s1);
    } else if (std::abs(la.y()) >= half_length_) {
      return false;
    }
  }
  const double t_in = std::max(t0, s0), t_out = std::min(t1, s1);
  if (t_in > t_out || t_in < 0.0 || t_in >= t_max) return false;
  hit.t = t_in;
  const int feature = t0 >= s0 ? 0 : (u.y() < 0.0 ? 1 : 2);
  fill(la + t_in * u, feature, hit);
  return true;
}

bool CylinderShape::supports(int feature, const Eigen::Vector3d& p) const noexcept {
  const Eigen::Vector3d l = pose_.to_local(p);
  const double r = std::hypot(l.x(), l.z());
  if (grown()) {
    if (feature == 0) return std::abs(l.y()) <= half_length_ + 1e-9 && std::abs(r - rho_) < 1e-8;
    if (feature == 1 || feature == 2) return r <= R_ + 1e-9;
    Eigen::Vector3d c;
    int region;
    return std::abs(core_distance(l, c, region) - r_) < 1e-8;
  }
  if (feature == 0) return std::abs(l.y()) <= half_length_ + 1e-9 && std::abs(r - rho_) < 1e-8;
  return r <= rho_ + 1e-9;
}

bool CylinderShape::nearest_on_round(int feature, const Eigen::Vector3d& x, Eigen::Vector3d& point,
                                     Eigen::Vector3d& normal, int& new_feature) const noexcept {
  if (grown()) {
    if (feature != 0 && feature != 3) return false;
    const Eigen::Vector3d l = pose_.to_local(x);
    Eigen::Vector3d c;
    int region;
    const double d = core_distance(l, c, region);
    if (region >= 0 && !(d < r_ && d > 1e-12)) return false;
    SegmentHit h;
    grown_nearest(l, h);
    point = h.point;
    normal = h.normal;
    new_feature = h.feature;
    return true;
  }
  if (feature != 0) return false;
  const Eigen::Vector3d l = pose_.to_local(x);
  const double r = std::hypot(l.x(), l.z());
  if (r >= rho_ || r < 1e-12 || std::abs(l.y()) >= half_length_) return false;
  SegmentHit h;
  fill(l, 0, h);
  point = h.point;
  normal = h.normal;
  new_feature = 0;
  return true;
}

}  // namespace haptic::plugins::bullet
