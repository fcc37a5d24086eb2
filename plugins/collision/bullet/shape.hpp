#pragma once
// One scene object as the proxy sees it: a solid grown by the probe radius
// (Minkowski sum with a sphere), answering the few queries the god object
// needs. Every query is exact, allocation-free and noexcept.
#include <cmath>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace haptic::plugins::bullet {

// The proxy is kept this far outside every surface (m), so that "outside" is
// never decided by rounding; depths are measured from the true surface.
inline constexpr double kSkin = 1e-9;

// The first entry of a segment a -> b into a shape.
struct SegmentHit {
  double t = 1.0;                                    // fraction of the segment
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // on the grown surface, world
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY(); // unit, out of the shape, world
  int feature = -1;                                  // shape-specific (face, triangle)
};

struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(-1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(1e300);
  bool unbounded = true;  // planes, infinite cylinders: never culled
};

class Shape {
 public:
  virtual ~Shape() = default;

  // First entry of a -> b into the grown shape with t < t_max. A start point
  // inside a solid shape gives t = 0 and the nearest surface point, so a proxy
  // that starts inside (after a reset) is pushed out.
  virtual bool intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                         SegmentHit& hit) const noexcept = 0;

  // The same, for a segment that starts on `feature` (the proxy sliding on
  // it): shapes may use a precomputed neighbourhood of the feature when the
  // whole segment lies in it. Exact either way.
  virtual bool intersect_near(int feature, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                              SegmentHit& hit) const noexcept {
    (void)feature;
    return intersect(a, b, t_max, hit);
  }

  // Whether the proxy at p (on the constraint plane of `feature`, kSkin out)
  // still lies over that feature, so the plane is still the surface there.
  virtual bool supports(int feature, const Eigen::Vector3d& p) const noexcept = 0;

  // Round features (sphere, capsule, cylinder side, rounded box edge): the
  // nearest point of the grown surface to x inside it, when unique. God-object
  // iterations on tangent planes converge to this point; computing it directly
  // makes curved surfaces exact in one step. False for flat features.
  virtual bool nearest_on_round(int feature, const Eigen::Vector3d& x, Eigen::Vector3d& point,
                                Eigen::Vector3d& normal, int& new_feature) const noexcept {
    (void)feature; (void)x; (void)point; (void)normal; (void)new_feature;
    return false;
  }

  // Whether a proxy starting at p (after a reset) is inside the grown shape;
  // then `hit` (t = 0) is the surface point it leaves through. Solids: the
  // start-inside answer of intersect(); meshes: only closed ones (or within
  // the probe radius of a sheet).
  virtual bool start_inside(const Eigen::Vector3d& p, SegmentHit& hit) const noexcept {
    return intersect(p, p, 1.0, hit) && hit.t == 0.0;
  }

  // True for solids whose constraint on a point is a single surface patch at a
  // time (every primitive and hull); false for triangle meshes.
  virtual bool convex() const noexcept { return true; }
  virtual long long triangle_count() const noexcept { return 0; }

  const Bounds& bounds() const noexcept { return bounds_; }

 protected:
  Bounds bounds_;
};

// Segment a -> b against an axis-aligned box, the slab test. True when the
// segment's parameter interval inside the box meets [0, t_max].
inline bool segment_hits_bounds(const Eigen::Vector3d& a, const Eigen::Vector3d& inv_dir,
                                const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                double t_max) noexcept {
  double t0 = 0.0, t1 = t_max;
  for (int i = 0; i < 3; ++i) {
    double ta = (lo[i] - a[i]) * inv_dir[i];
    double tb = (hi[i] - a[i]) * inv_dir[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = ta > t0 ? ta : t0;
    t1 = tb < t1 ? tb : t1;
    if (t0 > t1) return false;
  }
  return true;
}

// 1 / d per component, with zero components replaced by a tiny signed value
// so that the slab test never forms 0 * inf.
inline Eigen::Vector3d safe_inverse(const Eigen::Vector3d& d) noexcept {
  Eigen::Vector3d inv;
  for (int i = 0; i < 3; ++i) {
    const double c = std::abs(d[i]) < 1e-300 ? (std::signbit(d[i]) ? -1e-300 : 1e-300) : d[i];
    inv[i] = 1.0 / c;
  }
  return inv;
}

}  // namespace haptic::plugins::bullet
