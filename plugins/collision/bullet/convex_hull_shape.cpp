#include "convex_hull_shape.hpp"

#include <limits>
#include <stdexcept>

#include <LinearMath/btConvexHullComputer.h>

namespace haptic::plugins::bullet {

ConvexHullShape::ConvexHullShape(const Pose& pose, const std::vector<Eigen::Vector3d>& points_m) {
  std::vector<double> coords;
  coords.reserve(points_m.size() * 3);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& p : points_m) {
    const Eigen::Vector3d w = pose.to_world(p);
    coords.insert(coords.end(), {w.x(), w.y(), w.z()});
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  btConvexHullComputer hull;
  hull.compute(coords.data(), int(3 * sizeof(double)), int(points_m.size()), 0.0, 0.0);
  if (hull.faces.size() < 4) throw std::invalid_argument("the points span no volume (fewer than 4 hull faces)");
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i = 0; i < hull.vertices.size(); ++i)
    centroid += Eigen::Vector3d(hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z());
  centroid /= double(hull.vertices.size());
  for (int f = 0; f < hull.faces.size(); ++f) {
    // Newell's normal of the face polygon, robust for any vertex count.
    Eigen::Vector3d n = Eigen::Vector3d::Zero(), c = Eigen::Vector3d::Zero();
    int count = 0;
    const btConvexHullComputer::Edge* start = &hull.edges[hull.faces[f]];
    const btConvexHullComputer::Edge* e = start;
    do {
      const btVector3& s = hull.vertices[e->getSourceVertex()];
      const btVector3& t = hull.vertices[e->getTargetVertex()];
      n.x() += (s.y() - t.y()) * (s.z() + t.z());
      n.y() += (s.z() - t.z()) * (s.x() + t.x());
      n.z() += (s.x() - t.x()) * (s.y() + t.y());
      c += Eigen::Vector3d(s.x(), s.y(), s.z());
      ++count;
      e = e->getNextEdgeOfFace();
    } while (e != start && count < 100000);
    if (n.norm() <= 0.0) continue;
    n.normalize();
    c /= double(count);
    if (n.dot(c - centroid) < 0.0) n = -n;  // outward
    normals_.push_back(n);
    offsets_.push_back(n.dot(c));
  }
  if (normals_.size() < 4) throw std::invalid_argument("the points span no volume");
  bounds_.min = lo - Eigen::Vector3d::Constant(1e-9);
  bounds_.max = hi + Eigen::Vector3d::Constant(1e-9);
  bounds_.unbounded = false;
}

bool ConvexHullShape::intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                                SegmentHit& hit) const noexcept {
  const Eigen::Vector3d u = b - a;
  double t_in = 0.0, t_out = t_max;
  int entering = -1;
  int least = 0;  // face of least penetration, for a start inside
  double least_depth = -std::numeric_limits<double>::infinity();
  bool inside = true;
  for (std::size_t i = 0; i < normals_.size(); ++i) {
    const double s0 = normals_[i].dot(a) - offsets_[i];  // height above face i
    const double du = normals_[i].dot(u);
    if (s0 > least_depth) {
      least_depth = s0;
      least = int(i);
    }
    if (s0 >= 0.0) inside = false;
    if (du == 0.0) {
      if (s0 >= 0.0) return false;
      continue;
    }
    const double t = -s0 / du;
    if (du < 0.0) {
      if (s0 >= 0.0 && t >= t_in) {
        t_in = t;
        entering = int(i);
      }
    } else if (t < t_out) {
      t_out = t;
    }
    if (t_in > t_out) return false;
  }
  if (inside) {
    hit.t = 0.0;
    hit.normal = normals_[least];
    hit.point = a - least_depth * normals_[least];
    hit.feature = least;
    return true;
  }
  if (entering < 0 || t_in >= t_max || t_in > t_out) return false;
  hit.t = t_in;
  const Eigen::Vector3d x = a + t_in * u;
  hit.normal = normals_[entering];
  hit.point = x - (hit.normal.dot(x) - offsets_[entering]) * hit.normal;
  hit.feature = entering;
  return true;
}

bool ConvexHullShape::supports(int feature, const Eigen::Vector3d& p) const noexcept {
  for (std::size_t j = 0; j < normals_.size(); ++j)
    if (int(j) != feature && normals_[j].dot(p) > offsets_[j] + 1e-9) return false;
  return true;
}

}  // namespace haptic::plugins::bullet
