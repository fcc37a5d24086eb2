#include "convex_hull_shape.hpp"

#include <limits>
#include <stdexcept>

#include <LinearMath/btConvexHullComputer.h>

#include "grown_entry.hpp"

namespace haptic::plugins::bullet {

ConvexHullShape::ConvexHullShape(const Pose& pose, const std::vector<Eigen::Vector3d>& points_m,
                                 double probe_radius_m)
    : r_(probe_radius_m) {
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
  // The hull computer works on quantized coordinates; its output vertices are
  // near, not at, the input points, so the exact input point is used.
  std::vector<Eigen::Vector3d> exact(std::size_t(hull.vertices.size()));
  for (int i = 0; i < hull.vertices.size(); ++i) {
    const int o = i < hull.original_vertex_index.size() ? hull.original_vertex_index[i] : -1;
    exact[std::size_t(i)] = o >= 0 && std::size_t(o) < points_m.size()
                                ? pose.to_world(points_m[std::size_t(o)])
                                : Eigen::Vector3d(hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z());
  }
  auto vertex = [&](int i) { return exact[std::size_t(i)]; };
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i = 0; i < hull.vertices.size(); ++i) centroid += vertex(i);
  centroid /= double(hull.vertices.size());
  for (int f = 0; f < hull.faces.size(); ++f) {
    // Newell's normal of the face polygon, robust for any vertex count.
    Eigen::Vector3d n = Eigen::Vector3d::Zero(), c = Eigen::Vector3d::Zero();
    int count = 0;
    const btConvexHullComputer::Edge* start = &hull.edges[hull.faces[f]];
    const btConvexHullComputer::Edge* e = start;
    do {
      const Eigen::Vector3d s = vertex(e->getSourceVertex()), t = vertex(e->getTargetVertex());
      n.x() += (s.y() - t.y()) * (s.z() + t.z());
      n.y() += (s.z() - t.z()) * (s.x() + t.x());
      n.z() += (s.x() - t.x()) * (s.y() + t.y());
      c += s;
      ++count;
      e = e->getNextEdgeOfFace();
    } while (e != start && count < 100000);
    if (n.norm() <= 0.0) continue;
    n.normalize();
    c /= double(count);
    if (n.dot(c - centroid) < 0.0) n = -n;  // outward
    normals_.push_back(n);
    offsets_.push_back(n.dot(c));
    // The polygon's edges as in-plane half-planes (outward from the face).
    edge_begin_.push_back(edge_normals_.size());
    e = start;
    int guard = 0;
    do {
      const Eigen::Vector3d s = vertex(e->getSourceVertex()), t = vertex(e->getTargetVertex());
      Eigen::Vector3d m = (t - s).cross(n);
      if (m.norm() > 0.0) {
        m.normalize();
        if (m.dot(c - s) > 0.0) m = -m;
        edge_normals_.push_back(m);
        edge_offsets_.push_back(m.dot(s));
      }
      e = e->getNextEdgeOfFace();
    } while (e != start && ++guard < 100000);
  }
  edge_begin_.push_back(edge_normals_.size());
  for (int i = 0; i < hull.edges.size(); ++i) {
    const btConvexHullComputer::Edge& e = hull.edges[i];
    if (e.getSourceVertex() >= e.getTargetVertex()) continue;  // each edge once
    seg_start_.push_back(vertex(e.getSourceVertex()));
    seg_dir_.push_back(vertex(e.getTargetVertex()) - vertex(e.getSourceVertex()));
  }
  if (normals_.size() < 4) throw std::invalid_argument("the points span no volume");
  bounds_.min = lo - Eigen::Vector3d::Constant(1e-9 + r_);
  bounds_.max = hi + Eigen::Vector3d::Constant(1e-9 + r_);
  bounds_.unbounded = false;
}

bool ConvexHullShape::in_face(std::size_t f, const Eigen::Vector3d& y, double tol) const noexcept {
  for (std::size_t j = edge_begin_[f]; j < edge_begin_[f + 1]; ++j)
    if (edge_normals_[j].dot(y) > edge_offsets_[j] + tol) return false;
  return true;
}

double ConvexHullShape::distance(const Eigen::Vector3d& x, Eigen::Vector3d& c, int& face) const noexcept {
  // Outside the hull the nearest point lies on a face it is over, or on an
  // edge: the minimum over those candidates is exact.
  double best = std::numeric_limits<double>::infinity();
  bool outside = false;
  face = -1;
  for (std::size_t f = 0; f < normals_.size(); ++f) {
    const double s = normals_[f].dot(x) - offsets_[f];
    if (s <= 0.0) continue;
    outside = true;
    if (s >= best) continue;
    const Eigen::Vector3d y = x - s * normals_[f];
    if (in_face(f, y, 1e-12)) {
      best = s;
      c = y;
      face = int(f);
    }
  }
  if (!outside) {
    c = x;
    return 0.0;
  }
  for (std::size_t i = 0; i < seg_start_.size(); ++i) {
    const Eigen::Vector3d p = closest_on_segment(seg_start_[i], seg_dir_[i], x);
    const double d = (x - p).norm();
    if (d < best) {
      best = d;
      c = p;
      face = -1;
    }
  }
  return best;
}

void ConvexHullShape::grown_nearest(const Eigen::Vector3d& x, SegmentHit& hit) const noexcept {
  Eigen::Vector3d c;
  int face;
  const double d = distance(x, c, face);
  if (d > 1e-15) {
    hit.normal = face >= 0 ? normals_[std::size_t(face)] : Eigen::Vector3d((x - c) / d);
    hit.point = c + r_ * hit.normal;
    hit.feature = face >= 0 ? face : int(normals_.size());
    return;
  }
  // Inside the core: out through the face of least penetration.
  std::size_t least = 0;
  double least_s = -std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < normals_.size(); ++f) {
    const double s = normals_[f].dot(x) - offsets_[f];
    if (s > least_s) {
      least_s = s;
      least = f;
    }
  }
  hit.normal = normals_[least];
  hit.point = x + (r_ - least_s) * hit.normal;
  hit.feature = int(least);
}

bool ConvexHullShape::intersect_grown(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                                      SegmentHit& hit) const noexcept {
  Eigen::Vector3d c;
  int face;
  if (distance(a, c, face) < r_) {  // started inside: leave by the nearest surface point
    hit.t = 0.0;
    grown_nearest(a, hit);
    return true;
  }
  // The grown hull lies inside the hull of the offset planes: clip there
  // first (Cyrus-Beck), then find the exact entry from the clipped start.
  const Eigen::Vector3d u = b - a;
  double t_in = 0.0, t_out = t_max;
  for (std::size_t i = 0; i < normals_.size(); ++i) {
    const double s0 = normals_[i].dot(a) - offsets_[i] - r_;
    const double du = normals_[i].dot(u);
    if (du == 0.0) {
      if (s0 > 0.0) return false;
      continue;
    }
    const double t = -s0 / du;
    if (du < 0.0) {
      if (t > t_in) t_in = t;
    } else if (t < t_out) {
      t_out = t;
    }
    if (t_in > t_out) return false;
  }
  if (t_in >= t_max) return false;
  auto dist = [&](const Eigen::Vector3d& x, Eigen::Vector3d& ck) noexcept {
    int f;
    return distance(x, ck, f);
  };
  double t;
  if (!grown_entry(dist, a, u, r_, t_in, t_max, t, c)) return false;
  hit.t = t;
  grown_nearest(a + t * u, hit);
  return true;
}

bool ConvexHullShape::intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t_max,
                                SegmentHit& hit) const noexcept {
  if (r_ > 0.0) return intersect_grown(a, b, t_max, hit);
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
  if (r_ > 0.0) {
    if (feature == int(normals_.size())) {  // the rounding: still on it
      Eigen::Vector3d c;
      int face;
      return std::abs(distance(p, c, face) - r_) < 1e-8;
    }
    const std::size_t f = std::size_t(feature);
    return in_face(f, p - (normals_[f].dot(p) - offsets_[f]) * normals_[f], 1e-9);
  }
  for (std::size_t j = 0; j < normals_.size(); ++j)
    if (int(j) != feature && normals_[j].dot(p) > offsets_[j] + 1e-9) return false;
  return true;
}

bool ConvexHullShape::nearest_on_round(int feature, const Eigen::Vector3d& x, Eigen::Vector3d& point,
                                       Eigen::Vector3d& normal, int& new_feature) const noexcept {
  if (!(r_ > 0.0) || feature != int(normals_.size())) return false;
  Eigen::Vector3d c;
  int face;
  if (!(distance(x, c, face) < r_)) return false;
  SegmentHit h;
  grown_nearest(x, h);
  point = h.point;
  normal = h.normal;
  new_feature = h.feature;
  return true;
}

}  // namespace haptic::plugins::bullet
