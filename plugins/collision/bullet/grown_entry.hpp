#pragma once
// Entry of a segment into a convex core K grown by the probe radius r
// (K + a ball of radius r = every point within r of K), by the exact
// distance to K. Along a line, f(t) = dist(a + t u, K) - r is convex and,
// outside K, continuously differentiable (f' = n . u, n the unit direction
// from the nearest point of K). Newton's method started left of the first
// root of a convex function never overshoots it: each tangent lies below f,
// so every iterate stays at or before the root and f stays >= 0. The first
// root therefore cannot be missed, and it is reached quadratically (linearly
// only for an exactly grazing segment). Used for triangles, convex hulls and
// finite cylinders.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace haptic::plugins::bullet {

// m: f below this is "on the grown surface".
inline constexpr double kEntryTol = 1e-13;
// m: a start this far inside the grown surface, moving in, is an entry at
// t = 0. The proxy is kept kSkin (1e-9 m) off the surface it touches, which
// may put it that much inside a neighbouring surface at a concave crease.
inline constexpr double kInsideTol = 4e-9;
inline constexpr int kMaxNewton = 80;

// Nearest point of the segment p0 -> p0 + e to x.
inline Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& e,
                                          const Eigen::Vector3d& x) noexcept {
  const double len2 = e.squaredNorm();
  double s = len2 > 0.0 ? (x - p0).dot(e) / len2 : 0.0;
  s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
  return p0 + s * e;
}

// First t in [t0, t_max) with dist(a + t u, K) = r, the start a + t0 u being
// outside the grown core or at most kInsideTol inside it (then only if the
// segment moves inward). `dist(x, c)` returns dist(x, K) and sets c to the
// nearest point of K. On success `t` and `c` (nearest core point of the entry)
// are set.
template <class Dist>
bool grown_entry(Dist&& dist, const Eigen::Vector3d& a, const Eigen::Vector3d& u, double r, double t0,
                 double t_max, double& t, Eigen::Vector3d& c) noexcept {
  const double len = u.norm();
  if (!(len > 0.0)) return false;
  double tk = t0;
  for (int i = 0; i < kMaxNewton; ++i) {
    const Eigen::Vector3d x = a + tk * u;
    Eigen::Vector3d ck;
    const double d = dist(x, ck);
    const double f = d - r;
    if (f < -kInsideTol || !(d > 0.0)) return false;  // deep inside: not an entry
    const double df = (x - ck).dot(u) / d;
    if (f <= kEntryTol) {
      if (df >= 0.0) return false;  // touching but not moving in
      t = tk;
      c = ck;
      return true;
    }
    if (df >= 0.0) return false;                  // moving away: f only grows from here
    if (f >= (t_max - tk) * len) return false;    // f is 1-Lipschitz in t |u|: out of reach
    tk -= f / df;
    if (tk >= t_max) return false;
  }
  return false;
}

}  // namespace haptic::plugins::bullet
