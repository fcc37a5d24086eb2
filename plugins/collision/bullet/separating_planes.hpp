#pragma once
// A separating plane per triangle, remembered from one query to the next:
// the triangle lies on the side m . y <= h of the plane (|m| = 1), so
// dist(x, triangle) >= m . x - h for every point x, however far the probe has
// moved since the plane was taken (it only gets looser). The sphere probe
// rejects, with two dot products, the triangles that the plane proves out of
// its reach, before the exact test; only rejections are skipped, so every
// result is the one the exact test alone gives. A plane is taken from each
// exact distance the queries compute anyway: at x, with c the nearest point
// of the triangle, m = (x - c) / |x - c| (the tightest plane at x), h the
// largest m . v over the three corners (so the plane holds the triangle also
// when c is off by rounding). Preallocated (one plane per triangle); the
// state of a const query, so one object serves one thread at a time, as a
// collision backend does.
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace haptic::plugins::bullet {

class SeparatingPlanes {
 public:
  // n triangles, every plane unknown: the bounds are -inf (never reject).
  void reset(std::size_t n) {
    planes_.assign(n, Eigen::Vector4d(0.0, 0.0, 0.0, std::numeric_limits<double>::infinity()));
  }
  bool empty() const noexcept { return planes_.empty(); }

  // Lower bound of dist(x, triangle k), m.
  double point_bound(std::size_t k, const Eigen::Vector3d& x) const noexcept {
    const Eigen::Vector4d& p = planes_[k];
    return p.x() * x.x() + p.y() * x.y() + p.z() * x.z() - p.w();
  }
  // Lower bound of dist(a + t u, triangle k) over t in [0, t_end], m: the
  // plane's bound is affine along the segment, least at an end.
  double segment_bound(std::size_t k, const Eigen::Vector3d& a, const Eigen::Vector3d& u,
                       double t_end) const noexcept {
    const Eigen::Vector4d& p = planes_[k];
    const double ha = p.x() * a.x() + p.y() * a.y() + p.z() * a.z() - p.w();
    const double hb = ha + t_end * (p.x() * u.x() + p.y() * u.y() + p.z() * u.z());
    return ha < hb ? ha : hb;
  }

  // Takes the plane at x from the nearest point c of triangle k (corners v0,
  // v0 + e1, v0 + e2) at distance d = |x - c| > 0; d = 0 keeps the old plane.
  void refresh(std::size_t k, const Eigen::Vector3d& x, const Eigen::Vector3d& c, double d, const Eigen::Vector3d& v0,
               const Eigen::Vector3d& e1, const Eigen::Vector3d& e2) noexcept {
    if (!(d > 0.0)) return;
    const Eigen::Vector3d m = (x - c) / d;
    const double h0 = m.dot(v0);
    const double h1 = m.dot(v0 + e1);
    const double h2 = m.dot(v0 + e2);
    double h = h0 > h1 ? h0 : h1;
    h = h > h2 ? h : h2;
    planes_[k] = Eigen::Vector4d(m.x(), m.y(), m.z(), h);
  }

 private:
  std::vector<Eigen::Vector4d> planes_;
};

}  // namespace haptic::plugins::bullet
