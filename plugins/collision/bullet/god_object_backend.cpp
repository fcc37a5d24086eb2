#include "god_object_backend.hpp"

#include <limits>

#include <Eigen/LU>

namespace haptic::plugins::bullet {

namespace {
constexpr double kFeasibleTol = 1e-12;  // m, slack of the QP feasibility test
constexpr double kParallel = 1e-9;      // 1 - cos: planes this close are one plane
}  // namespace

GodObjectBackend::GodObjectBackend(std::vector<std::unique_ptr<Shape>> shapes,
                                   std::vector<Material> materials)
    : shapes_(std::move(shapes)), materials_(std::move(materials)) {
  materials_.resize(shapes_.size());
}

void GodObjectBackend::reset() {
  has_proxy_ = false;
  count_ = 0;
  last_contacts_ = 0;
}

void GodObjectBackend::set_material(std::size_t object, const Material& material) noexcept {
  if (object < materials_.size()) materials_[object] = material;
}

const std::vector<std::string>& GodObjectBackend::signal_names() const {
  static const std::vector<std::string> names{"proxy_x_m", "proxy_y_m", "proxy_z_m", "contacts",
                                              "proxy_iterations"};
  return names;
}

void GodObjectBackend::read_signals(std::span<double> out) const noexcept {
  const double values[5] = {proxy_.x(), proxy_.y(), proxy_.z(), double(last_contacts_),
                            double(iterations_)};
  for (std::size_t i = 0; i < out.size() && i < 5; ++i) out[i] = values[i];
}

bool GodObjectBackend::sweep(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int ignore,
                             SegmentHit& hit, int& object, int hint_object, int hint_feature) const noexcept {
  if (a == b) return false;
  const Eigen::Vector3d inv = safe_inverse(b - a);
  double best = 1.0;
  bool found = false;
  SegmentHit h;
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    if (int(i) == ignore) continue;
    const Shape& s = *shapes_[i];
    const Bounds& bb = s.bounds();
    if (!bb.unbounded && !segment_hits_bounds(a, inv, bb.min, bb.max, best)) continue;
    const bool found_here = int(i) == hint_object ? s.intersect_near(hint_feature, a, b, best, h)
                                                  : s.intersect(a, b, best, h);
    if (found_here) {
      hit = h;
      object = int(i);
      best = h.t;
      found = true;
    }
  }
  return found;
}

bool GodObjectBackend::feasible(const Eigen::Vector3d& x) const noexcept {
  for (int i = 0; i < count_; ++i) {
    const Constraint& c = constraints_[i];
    if (c.n.dot(x) < c.d + kSkin - kFeasibleTol) return false;
  }
  return true;
}

// The point nearest the HIP on the feasible side of every constraint plane:
// a tiny QP solved by trying each active set (at most 7) and keeping the
// nearest feasible projection, which is the optimum of a convex QP.
Eigen::Vector3d GodObjectBackend::solve_goal(const Eigen::Vector3d& hip,
                                             const Eigen::Vector3d& fallback) const noexcept {
  if (feasible(hip)) return hip;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_x = fallback;
  for (int mask = 1; mask < (1 << count_); ++mask) {
    int idx[kMaxConstraints];
    int k = 0;
    for (int i = 0; i < count_; ++i)
      if (mask & (1 << i)) idx[k++] = i;
    Eigen::Vector3d x;
    if (k == 1) {
      const Constraint& c = constraints_[idx[0]];
      x = hip + (c.d + kSkin - c.n.dot(hip)) * c.n;
    } else if (k == 2) {
      const Constraint& c1 = constraints_[idx[0]];
      const Constraint& c2 = constraints_[idx[1]];
      const double g = c1.n.dot(c2.n);
      const double det = 1.0 - g * g;
      if (det < 1e-12) continue;
      const double r1 = c1.d + kSkin - c1.n.dot(hip);
      const double r2 = c2.d + kSkin - c2.n.dot(hip);
      const double l1 = (r1 - g * r2) / det;
      const double l2 = (r2 - g * r1) / det;
      x = hip + l1 * c1.n + l2 * c2.n;
    } else {
      Eigen::Matrix3d nt;
      Eigen::Vector3d rhs;
      for (int j = 0; j < 3; ++j) {
        nt.row(j) = constraints_[idx[j]].n.transpose();
        rhs[j] = constraints_[idx[j]].d + kSkin;
      }
      const double det = nt.determinant();
      if (std::abs(det) < 1e-9) continue;
      x = nt.inverse() * rhs;
    }
    if (!feasible(x)) continue;
    const double d2 = (x - hip).squaredNorm();
    if (d2 < best) {
      best = d2;
      best_x = x;
    }
  }
  return best_x;
}

void GodObjectBackend::add_constraint(const SegmentHit& hit, int object) noexcept {
  Constraint c;
  c.n = hit.normal;
  c.d = hit.normal.dot(hit.point);
  c.object = object;
  c.feature = hit.feature;
  const bool convex = shapes_[object]->convex();
  for (int i = 0; i < count_; ++i) {
    Constraint& o = constraints_[i];
    if (o.object == object && (convex || o.n.dot(c.n) > 1.0 - kParallel)) {
      o = c;  // a convex solid holds a point by one patch at a time
      return;
    }
  }
  if (count_ < kMaxConstraints) {
    constraints_[count_++] = c;
  } else {
    constraints_[kMaxConstraints - 1] = c;
  }
}

// A round surface holds the proxy at the point nearest the HIP; go there
// directly (exact, one step) unless that would flip to the far side of a thin
// object or pass through another one.
void GodObjectBackend::refine_round(const Eigen::Vector3d& hip, Eigen::Vector3d& p) noexcept {
  if (count_ != 1) return;
  Constraint& c = constraints_[0];
  Eigen::Vector3d point, normal;
  int feature = c.feature;
  if (!shapes_[c.object]->nearest_on_round(c.feature, hip, point, normal, feature)) return;
  if (normal.dot(c.n) <= 0.0) return;
  const Eigen::Vector3d target = point + kSkin * normal;
  SegmentHit hit;
  int object;
  if (sweep(p, target, c.object, hit, object)) return;
  p = target;
  c.n = normal;
  c.d = normal.dot(point);
  c.feature = feature;
}

void GodObjectBackend::push_out(Eigen::Vector3d& p) noexcept {
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    SegmentHit hit;
    if (shapes_[i]->start_inside(p, hit)) {
      p = hit.point + kSkin * hit.normal;
      add_constraint(hit, int(i));
    }
  }
}

std::size_t GodObjectBackend::query(const Eigen::Vector3d& hip, std::span<Contact> out) noexcept {
  hip_ = hip;
  Eigen::Vector3d p = proxy_;
  if (!has_proxy_) {
    p = hip;
    count_ = 0;
    has_proxy_ = true;
    push_out(p);
  }
  int iter = 0;
  SegmentHit hit;
  int object = -1;
  for (; iter < kMaxIterations; ++iter) {
    refine_round(hip, p);
    const Eigen::Vector3d goal = solve_goal(hip, p);
    const int hint_object = count_ == 1 ? constraints_[0].object : -1;
    const int hint_feature = count_ == 1 ? constraints_[0].feature : -1;
    if (sweep(p, goal, -1, hit, object, hint_object, hint_feature)) {
      p = hit.point + kSkin * hit.normal;
      add_constraint(hit, object);
      continue;
    }
    p = goal;
    // Planes the proxy has left (the HIP came out) no longer hold it.
    int kept = 0;
    for (int i = 0; i < count_; ++i) {
      const Constraint& c = constraints_[i];
      if (c.n.dot(p) <= c.d + kSkin + 1e-12) constraints_[kept++] = c;
    }
    count_ = kept;
    if (count_ == 0) break;
    bool supported = true;
    for (int i = 0; i < count_ && supported; ++i)
      supported = shapes_[constraints_[i].object]->supports(constraints_[i].feature, p);
    if (supported) break;
    // The proxy slid past the end of a face: look again from here (near the
    // face it left, most likely onto its neighbour).
    const int left_object = constraints_[0].object, left_feature = constraints_[0].feature;
    count_ = 0;
    if (!sweep(p, hip, -1, hit, object, left_object, left_feature)) {
      p = hip;
      break;
    }
    p = hit.point + kSkin * hit.normal;
    add_constraint(hit, object);
  }
  proxy_ = p;
  iterations_ = iter + 1;

  std::size_t n = 0;
  for (int i = 0; i < count_ && n < out.size(); ++i) {
    const Constraint& c = constraints_[i];
    const double depth = c.d - c.n.dot(hip);
    if (depth <= 0.0) continue;
    Contact& k = out[n++];
    k.object = c.object;
    k.point_world_m = p - (c.n.dot(p) - c.d) * c.n;
    k.normal_world = c.n;
    k.depth_m = depth;
    k.material = materials_[c.object];
  }
  last_contacts_ = n;
  return n;
}

}  // namespace haptic::plugins::bullet
