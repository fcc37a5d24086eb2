#pragma once
// Entry of a segment a + t u (t in [0, t_max)) into round solids; the start
// is outside. Each returns the entry parameter in `t`.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace haptic::plugins::bullet {

// Ball of radius `radius` around `center`.
inline bool enter_ball(const Eigen::Vector3d& a, const Eigen::Vector3d& u, const Eigen::Vector3d& center,
                       double radius, double t_max, double& t) noexcept {
  const Eigen::Vector3d m = a - center;
  const double A = u.squaredNorm();
  const double B = m.dot(u);  // half of the linear coefficient
  const double C = m.squaredNorm() - radius * radius;
  if (A <= 0.0 || B >= 0.0) return false;  // not moving toward the centre
  const double disc = B * B - A * C;
  if (disc < 0.0) return false;
  // Stable smaller root of A t^2 + 2 B t + C = 0 (B < 0).
  const double root = C / (-B + std::sqrt(disc));
  if (root < 0.0 || root >= t_max) return false;
  t = root;
  return true;
}

// Infinite cylinder of radius `radius` around the local y axis (x, z plane
// distances); the side only, entry between heights [y_lo, y_hi].
inline bool enter_y_tube(const Eigen::Vector3d& a, const Eigen::Vector3d& u, double radius, double y_lo,
                         double y_hi, double t_max, double& t) noexcept {
  const double A = u.x() * u.x() + u.z() * u.z();
  const double B = a.x() * u.x() + a.z() * u.z();
  const double C = a.x() * a.x() + a.z() * a.z() - radius * radius;
  if (A <= 0.0 || B >= 0.0) return false;
  const double disc = B * B - A * C;
  if (disc < 0.0) return false;
  const double root = C / (-B + std::sqrt(disc));
  if (root < 0.0 || root >= t_max) return false;
  const double y = a.y() + root * u.y();
  if (y < y_lo || y > y_hi) return false;
  t = root;
  return true;
}

// Capsule: segment p0 -> p1 grown by `radius`. General orientation.
inline bool enter_capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& u, const Eigen::Vector3d& p0,
                          const Eigen::Vector3d& p1, double radius, double t_max, double& t) noexcept {
  double best = t_max;
  bool found = false;
  double tt;
  const Eigen::Vector3d axis = p1 - p0;
  const double len2 = axis.squaredNorm();
  if (len2 > 0.0) {
    // Side: components perpendicular to the axis.
    const Eigen::Vector3d m = a - p0;
    const double mu = m.dot(axis) / len2, uu = u.dot(axis) / len2;
    const Eigen::Vector3d mp = m - mu * axis, up = u - uu * axis;
    const double A = up.squaredNorm();
    const double B = mp.dot(up);
    const double C = mp.squaredNorm() - radius * radius;
    if (A > 0.0 && B < 0.0) {
      const double disc = B * B - A * C;
      if (disc >= 0.0) {
        const double root = C / (-B + std::sqrt(disc));
        const double s = mu + root * uu;  // position along the axis, 0..1 on the side
        if (root >= 0.0 && root < best && s >= 0.0 && s <= 1.0) {
          best = root;
          found = true;
        }
      }
    }
  }
  if (enter_ball(a, u, p0, radius, best, tt)) {
    best = tt;
    found = true;
  }
  if (enter_ball(a, u, p1, radius, best, tt)) {
    best = tt;
    found = true;
  }
  if (found) t = best;
  return found;
}

// Slab test against the box |x_i| <= e_i: entry parameter and entering axis.
// False when the segment misses or starts inside.
inline bool enter_box(const Eigen::Vector3d& a, const Eigen::Vector3d& u, const Eigen::Vector3d& e,
                      double t_max, double& t, int& axis) noexcept {
  double t_in = -1.0, t_out = t_max;
  int k = -1;
  for (int i = 0; i < 3; ++i) {
    if (u[i] == 0.0) {
      if (a[i] <= -e[i] || a[i] >= e[i]) return false;
      continue;
    }
    double ta = (-e[i] - a[i]) / u[i];
    double tb = (e[i] - a[i]) / u[i];
    if (ta > tb) std::swap(ta, tb);
    if (ta > t_in) {
      t_in = ta;
      k = i;
    }
    t_out = std::min(t_out, tb);
    if (t_in > t_out) return false;
  }
  if (k < 0 || t_in < 0.0 || t_in >= t_max) return false;
  t = t_in;
  axis = k;
  return true;
}

}  // namespace haptic::plugins::bullet
