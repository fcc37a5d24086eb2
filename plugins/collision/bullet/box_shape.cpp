#include "box_shape.hpp"

#include <cmath>

#include "segment_entry.hpp"

namespace haptic::plugins::bullet {

BoxShape::BoxShape(const Pose& pose, const Eigen::Vector3d& half_extents_m, double probe_radius_m)
    : pose_(pose), e_(half_extents_m), r_(probe_radius_m) {
  const Eigen::Vector3d ext =
      pose_.rotation.cwiseAbs() * (e_ + Eigen::Vector3d::Constant(r_)) + Eigen::Vector3d::Constant(1e-9);
  bounds_.min = pose_.position_m - ext;
  bounds_.max = pose_.position_m + ext;
  bounds_.unbounded = false;
}

void BoxShape::snap(const Eigen::Vector3d& l, int face, SegmentHit& hit) const noexcept {
  Eigen::Vector3d p = l, n = Eigen::Vector3d::Zero();
  if (face >= 0) {
    const int k = face / 2;
    const double s = face % 2 == 0 ? 1.0 : -1.0;
    p[k] = s * (e_[k] + r_);
    n[k] = s;
  } else {
    const Eigen::Vector3d c = l.cwiseMax(-e_).cwiseMin(e_);
    Eigen::Vector3d v = l - c;
    const double len = v.norm();
    n = len > 1e-15 ? Eigen::Vector3d(v / len) : Eigen::Vector3d::UnitY();
    p = c + r_ * n;
    face = kRounded;
  }
  hit.point = pose_.to_world(p);
  hit.normal = pose_.dir_to_world(n);
  hit.feature = face;
}

bool BoxShape::intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                         SegmentHit& hit) const noexcept {
  const Eigen::Vector3d la = pose_.to_local(a);
  const Eigen::Vector3d q = la.cwiseAbs() - e_;
  const double outside = q.cwiseMax(0.0).norm();
  if (q.maxCoeff() < 0.0 || (r_ > 0.0 && outside < r_)) {
    // Started inside: leave through the nearest face (or the rounding).
    hit.t = 0.0;
    if (q.maxCoeff() < 0.0) {
      int k;
      q.maxCoeff(&k);
      snap(la, 2 * k + (la[k] >= 0.0 ? 0 : 1), hit);
    } else {
      snap(la, -1, hit);
    }
    return true;
  }
  const Eigen::Vector3d u = pose_.to_local(b) - la;
  const Eigen::Vector3d grown = e_ + Eigen::Vector3d::Constant(r_);
  double t;
  int axis;
  if (!enter_box(la, u, grown, t_max, t, axis)) return false;
  const Eigen::Vector3d x = la + t * u;
  bool on_face = true;
  for (int j = 0; j < 3; ++j)
    if (j != axis && std::abs(x[j]) > e_[j]) on_face = false;
  if (on_face || r_ == 0.0) {
    hit.t = t;
    snap(x, 2 * axis + (u[axis] < 0.0 ? 0 : 1), hit);
    return true;
  }
  // Entered the grown box at a corner region: the rounded box is the union
  // of three face slabs and twelve edge capsules; take the earliest entry.
  double best = t_max;
  int best_face = -2;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d ext = e_;
    ext[k] += r_;
    double tk;
    int ak;
    if (enter_box(la, u, ext, best, tk, ak) && ak == k) {
      best = tk;
      best_face = 2 * k + (u[k] < 0.0 ? 0 : 1);
    }
  }
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    for (int corner = 0; corner < 4; ++corner) {
      Eigen::Vector3d p0, p1;
      p0[i] = p1[i] = (corner & 1) ? e_[i] : -e_[i];
      p0[j] = p1[j] = (corner & 2) ? e_[j] : -e_[j];
      p0[k] = -e_[k];
      p1[k] = e_[k];
      double tc;
      if (enter_capsule(la, u, p0, p1, r_, best, tc)) {
        best = tc;
        best_face = -1;
      }
    }
  }
  if (best_face == -2) return false;
  hit.t = best;
  snap(la + best * u, best_face, hit);
  return true;
}

bool BoxShape::supports(int feature, const Eigen::Vector3d& p) const noexcept {
  const Eigen::Vector3d l = pose_.to_local(p);
  if (feature == kRounded) {
    const Eigen::Vector3d q = l.cwiseAbs() - e_;
    return std::abs(q.cwiseMax(0.0).norm() - r_) < 1e-8;
  }
  const int k = feature / 2;
  for (int j = 0; j < 3; ++j)
    if (j != k && std::abs(l[j]) > e_[j] + 1e-12) return false;
  return true;
}

bool BoxShape::nearest_on_round(int, const Eigen::Vector3d& x, Eigen::Vector3d& point,
                                Eigen::Vector3d& normal, int& new_feature) const noexcept {
  if (r_ <= 0.0) return false;
  const Eigen::Vector3d l = pose_.to_local(x);
  const Eigen::Vector3d q = l.cwiseAbs() - e_;
  int outside_axes = 0, k = 0;
  for (int i = 0; i < 3; ++i)
    if (q[i] > 0.0) {
      ++outside_axes;
      k = i;
    }
  // Inside the core box the faces hold the proxy as flat god-object faces.
  if (outside_axes == 0) return false;
  const double dist = q.cwiseMax(0.0).norm();
  if (dist >= r_) return false;
  SegmentHit h;
  snap(l, outside_axes == 1 ? 2 * k + (l[k] >= 0.0 ? 0 : 1) : -1, h);
  point = h.point;
  normal = h.normal;
  new_feature = h.feature;
  return true;
}

}  // namespace haptic::plugins::bullet
