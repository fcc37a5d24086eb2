#pragma once
// A bounding-volume hierarchy of axis-aligned boxes over a set of items
// (triangles), for first-hit segment queries. Binary, median split on the
// longest axis, float bounds rounded outward (queries stay exact in double),
// depth-first layout (left child right after its parent) for cache locality.
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace haptic::plugins::bullet {

class AabbTree {
 public:
  struct Node {
    float lo[3];
    float hi[3];
    std::uint32_t index;  // leaf: first item; inner: right child
    std::uint32_t count;  // leaf: item count (> 0); inner: 0
  };

  // Builds the tree over `boxes`; `order` receives the item permutation:
  // leaf items are order[index .. index + count).
  void build(const std::vector<Eigen::AlignedBox3d>& boxes, std::vector<int>& order, int leaf_size = 4);

  // Visits, nearest first, every leaf whose box the segment a + t u,
  // t in [0, t_max), meets. visit(first, count, t_max) tests the items and
  // lowers t_max to the best hit so far, which prunes the rest.
  template <class Visit>
  void segment_query(const Eigen::Vector3d& a, const Eigen::Vector3d& inv_u, double& t_max,
                     Visit&& visit) const noexcept;

  // Calls visit(item) for every leaf item whose leaf box overlaps [lo, hi]
  // (a superset of the items whose own boxes do; the caller filters).
  template <class Visit>
  void box_query(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Visit&& visit) const;

  // Visits every leaf whose box is nearer to x than sqrt(best_d2), nearest
  // box first. visit(first, count, best_d2) tests the items and lowers
  // best_d2 (squared distance, m^2) to the nearest one so far.
  template <class Visit>
  void nearest_query(const Eigen::Vector3d& x, double& best_d2, Visit&& visit) const noexcept;

  std::size_t node_count() const noexcept { return nodes_.size(); }
  int depth() const noexcept { return depth_; }

 private:
  static bool enter(const Node& n, const Eigen::Vector3d& a, const Eigen::Vector3d& inv, double t_max,
                    double& t) noexcept {
    double t0 = 0.0, t1 = t_max;
    for (int i = 0; i < 3; ++i) {
      double ta = (double(n.lo[i]) - a[i]) * inv[i];
      double tb = (double(n.hi[i]) - a[i]) * inv[i];
      if (ta > tb) std::swap(ta, tb);
      t0 = ta > t0 ? ta : t0;
      t1 = tb < t1 ? tb : t1;
    }
    t = t0;
    return t0 <= t1;
  }
  static double box_d2(const Node& n, const Eigen::Vector3d& x) noexcept {
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double lo = double(n.lo[i]) - x[i], hi = x[i] - double(n.hi[i]);
      const double g = lo > 0.0 ? lo : (hi > 0.0 ? hi : 0.0);
      d2 += g * g;
    }
    return d2;
  }
  std::uint32_t build_range(const std::vector<Eigen::AlignedBox3d>& boxes,
                            const std::vector<Eigen::Vector3d>& centroids, std::vector<int>& order,
                            int begin, int end, int leaf_size, int level);

  std::vector<Node> nodes_;
  int depth_ = 0;
};

template <class Visit>
void AabbTree::segment_query(const Eigen::Vector3d& a, const Eigen::Vector3d& inv, double& t_max,
                             Visit&& visit) const noexcept {
  if (nodes_.empty()) return;
  struct Entry {
    std::uint32_t node;
    double t;
  };
  Entry stack[96];  // depth is bounded by the median split: log2(n) + 1
  int sp = 0;
  double t;
  if (!enter(nodes_[0], a, inv, t_max, t)) return;
  std::uint32_t i = 0;
  for (;;) {
    const Node& n = nodes_[i];
    bool next = false;
    if (n.count > 0) {
      visit(n.index, n.count, t_max);
    } else {
      const std::uint32_t l = i + 1, r = n.index;
      double tl, tr;
      const bool hl = enter(nodes_[l], a, inv, t_max, tl);
      const bool hr = enter(nodes_[r], a, inv, t_max, tr);
      if (hl && hr) {
        if (tl <= tr) {
          stack[sp++] = {r, tr};
          i = l;
        } else {
          stack[sp++] = {l, tl};
          i = r;
        }
        next = true;
      } else if (hl || hr) {
        i = hl ? l : r;
        next = true;
      }
    }
    if (next) continue;
    // Pop the nearest pending node that can still beat the best hit.
    for (;;) {
      if (sp == 0) return;
      const Entry e = stack[--sp];
      if (e.t < t_max) {
        i = e.node;
        break;
      }
    }
  }
}

template <class Visit>
void AabbTree::nearest_query(const Eigen::Vector3d& x, double& best_d2, Visit&& visit) const noexcept {
  if (nodes_.empty()) return;
  struct Entry {
    std::uint32_t node;
    double d2;
  };
  Entry stack[96];
  int sp = 0;
  std::uint32_t i = 0;
  if (box_d2(nodes_[0], x) >= best_d2) return;
  for (;;) {
    const Node& n = nodes_[i];
    bool next = false;
    if (n.count > 0) {
      visit(n.index, n.count, best_d2);
    } else {
      const std::uint32_t l = i + 1, r = n.index;
      const double dl = box_d2(nodes_[l], x), dr = box_d2(nodes_[r], x);
      const bool hl = dl < best_d2, hr = dr < best_d2;
      if (hl && hr) {
        if (dl <= dr) {
          stack[sp++] = {r, dr};
          i = l;
        } else {
          stack[sp++] = {l, dl};
          i = r;
        }
        next = true;
      } else if (hl || hr) {
        i = hl ? l : r;
        next = true;
      }
    }
    if (next) continue;
    for (;;) {
      if (sp == 0) return;
      const Entry e = stack[--sp];
      if (e.d2 < best_d2) {
        i = e.node;
        break;
      }
    }
  }
}

template <class Visit>
void AabbTree::box_query(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Visit&& visit) const {
  if (nodes_.empty()) return;
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[stack.back()];
    const std::uint32_t i = stack.back();
    stack.pop_back();
    bool overlap = true;
    for (int k = 0; k < 3; ++k) overlap = overlap && double(n.lo[k]) <= hi[k] && double(n.hi[k]) >= lo[k];
    if (!overlap) continue;
    if (n.count > 0) {
      for (std::uint32_t j = n.index; j < n.index + n.count; ++j) visit(j);
    } else {
      stack.push_back(i + 1);
      stack.push_back(n.index);
    }
  }
}

}  // namespace haptic::plugins::bullet
