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

  // segment_query over boxes that were grown by `grow` (m) around their items,
  // also skipping every node whose core box (shrunk back by grow) lies
  // farther than `reach` (m) from the box of the segment's part [0, t_max):
  // no item in it can come within reach of the segment. Pruning only: the
  // leaves it still visits are visited in the order, and with the t_max,
  // that segment_query visits them (a skipped subtree would only have held
  // items the caller rejects, which leave t_max as it is).
  template <class Visit>
  void grown_segment_query(const Eigen::Vector3d& a, const Eigen::Vector3d& inv_u, const Eigen::Vector3d& u,
                           double grow, double reach, double& t_max, Visit&& visit,
                           std::uint32_t start = 0) const noexcept;

  // The node where every segment_query (or grown_segment_query) of a segment
  // inside the box [lo, hi] first has a choice to make: above it, the other
  // child's box is at least `slack` (m) from [lo, hi], so those queries
  // descend to it and stack nothing; starting there visits the same leaves in
  // the same order. kNone when the root's box misses [lo, hi].
  static constexpr std::uint32_t kNone = 0xffffffffu;
  std::uint32_t local_root(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double slack) const noexcept;

  // Calls visit(item) for every leaf item whose leaf box overlaps [lo, hi]
  // (a superset of the items whose own boxes do; the caller filters).
  template <class Visit>
  void box_query(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Visit&& visit) const;
  // The same without allocating, by leaves in tree order: visit(first,
  // count) returns false to stop, and then so does leaf_box_query.
  template <class Visit>
  bool leaf_box_query(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Visit&& visit) const noexcept;

  // Visits every leaf whose box is nearer to x than sqrt(best_d2), nearest
  // box first. visit(first, count, best_d2) tests the items and lowers
  // best_d2 (squared distance, m^2) to the nearest one so far.
  template <class Visit>
  void nearest_query(const Eigen::Vector3d& x, double& best_d2, Visit&& visit) const noexcept;
  // nearest_query over boxes grown by `grow` (m) around their items, also
  // skipping every node whose core box (shrunk back by grow) is surely not
  // nearer than sqrt(best_d2); the nodes still visited are visited in
  // nearest_query's order with its bounds.
  template <class Visit>
  void grown_nearest_query(const Eigen::Vector3d& x, double grow, double& best_d2, Visit&& visit) const noexcept;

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
  template <class Key, class Visit>
  void best_first(double& bound, Key&& key, Visit&& visit) const noexcept;
  // best_first with key() answering kMiss, kHit or kPruned (the node would be
  // visited, but nothing in it can lower the bound): pruned nodes keep their
  // place in the order and are never entered.
  static constexpr int kMiss = 0, kHit = 1, kPruned = 2;
  template <class Key, class Visit>
  void best_first_pruned(double& bound, Key&& key, Visit&& visit, std::uint32_t start) const noexcept;
  std::uint32_t build_range(const std::vector<Eigen::AlignedBox3d>& boxes,
                            const std::vector<Eigen::Vector3d>& centroids, std::vector<int>& order,
                            int begin, int end, int leaf_size, int level);

  std::vector<Node> nodes_;
  int depth_ = 0;
};

// Best-first descent: children whose key beats `bound` are visited, the
// better one first; the other waits on a stack and is dropped when the bound
// has meanwhile fallen below its key. key(node, bound, k) says whether the
// node can beat the bound and sets its key k; visit(first, count, bound)
// tests a leaf and may lower the bound.
template <class Key, class Visit>
void AabbTree::best_first(double& bound, Key&& key, Visit&& visit) const noexcept {
  // best_first_pruned from the root with no node pruned: the same descent.
  best_first_pruned(
      bound, [&](const Node& n, double b, double& k) { return key(n, b, k) ? kHit : kMiss; }, visit, 0);
}

template <class Key, class Visit>
void AabbTree::best_first_pruned(double& bound, Key&& key, Visit&& visit, std::uint32_t start) const noexcept {
  if (nodes_.empty() || start == kNone) return;
  struct Entry {
    std::uint32_t node;
    double key;
  };
  Entry stack[96];
  int sp = 0;
  double k;
  if (key(nodes_[start], bound, k) != kHit) return;
  std::uint32_t i = start;
  for (;;) {
    const Node& n = nodes_[i];
    bool next = false;
    if (n.count > 0) {
      visit(n.index, n.count, bound);
    } else {
      const std::uint32_t l = i + 1, r = n.index;
      double kl, kr;
      const int sl = key(nodes_[l], bound, kl);
      const int sr = key(nodes_[r], bound, kr);
      if (sl != kMiss && sr != kMiss) {
        // best_first goes to the nearer child and stacks the other.
        const bool left = kl <= kr;
        const std::uint32_t near = left ? l : r, far = left ? r : l;
        const int sn = left ? sl : sr, sf = left ? sr : sl;
        const double kf = left ? kr : kl;
        if (sn == kHit) {
          if (sf == kHit) stack[sp++] = {far, kf};
          i = near;
          next = true;
        } else if (sf == kHit && kf < bound) {
          // Popped right after the nearer subtree, which leaves the bound as it is.
          i = far;
          next = true;
        }
      } else if (sl == kHit || sr == kHit) {
        i = sl == kHit ? l : r;
        next = true;
      }
    }
    if (next) continue;
    for (;;) {
      if (sp == 0) return;
      const Entry e = stack[--sp];
      if (e.key < bound) {
        i = e.node;
        break;
      }
    }
  }
}

template <class Visit>
void AabbTree::grown_segment_query(const Eigen::Vector3d& a, const Eigen::Vector3d& inv, const Eigen::Vector3d& u,
                                   double grow, double reach, double& t_max, Visit&& visit,
                                   std::uint32_t start) const noexcept {
  const double reach2 = reach * reach;
  // The box of the segment's part [0, bound), renewed when the bound falls.
  double box_bound = -1.0, smin[3] = {0.0, 0.0, 0.0}, smax[3] = {0.0, 0.0, 0.0};
  best_first_pruned(
      t_max,
      [&](const Node& n, double bound, double& t) {
        // A start inside the box is entered at t = 0, as enter() finds.
        if (a[0] >= double(n.lo[0]) && a[0] <= double(n.hi[0]) && a[1] >= double(n.lo[1]) &&
            a[1] <= double(n.hi[1]) && a[2] >= double(n.lo[2]) && a[2] <= double(n.hi[2])) {
          t = 0.0;
        } else if (!enter(n, a, inv, bound, t)) {
          return kMiss;
        }
        if (bound != box_bound) {
          box_bound = bound;
          for (int i = 0; i < 3; ++i) {
            const double b = a[i] + bound * u[i];
            // Its bounds moved in by `grow`: their gap to the node's box is
            // the gap between the segment's box and the node's core box (up
            // to rounding, ~1e-17 m, far inside the caller's margin).
            smin[i] = (a[i] < b ? a[i] : b) + grow;
            smax[i] = (a[i] < b ? b : a[i]) - grow;
          }
        }
        // Squared distance between the segment's box and the node's core box.
        double g2 = 0.0;
        for (int i = 0; i < 3; ++i) {
          const double below = double(n.lo[i]) - smax[i], above = smin[i] - double(n.hi[i]);
          const double g = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
          g2 += g * g;
        }
        return g2 > reach2 ? kPruned : kHit;
      },
      visit, start);
}

template <class Visit>
void AabbTree::segment_query(const Eigen::Vector3d& a, const Eigen::Vector3d& inv, double& t_max,
                             Visit&& visit) const noexcept {
  best_first(
      t_max, [&](const Node& n, double bound, double& t) { return enter(n, a, inv, bound, t); },
      visit);
}

template <class Visit>
void AabbTree::grown_nearest_query(const Eigen::Vector3d& x, double grow, double& best_d2,
                                   Visit&& visit) const noexcept {
  best_first_pruned(
      best_d2,
      [&](const Node& n, double bound, double& d2) {
        d2 = box_d2(n, x);
        if (!(d2 < bound)) return kMiss;
        double c2 = 0.0;
        for (int i = 0; i < 3; ++i) {
          const double lo = double(n.lo[i]) + grow - x[i], hi = x[i] - (double(n.hi[i]) - grow);
          const double g = lo > 0.0 ? lo : (hi > 0.0 ? hi : 0.0);
          c2 += g * g;
        }
        // Relative and absolute room for the rounding of the items' squared distances.
        return c2 > bound * (1.0 + 1e-8) + 1e-24 ? kPruned : kHit;
      },
      visit, 0);
}

template <class Visit>
void AabbTree::nearest_query(const Eigen::Vector3d& x, double& best_d2, Visit&& visit) const noexcept {
  best_first(
      best_d2,
      [&](const Node& n, double bound, double& d2) {
        d2 = box_d2(n, x);
        return d2 < bound;
      },
      visit);
}


template <class Visit>
bool AabbTree::leaf_box_query(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Visit&& visit) const noexcept {
  if (nodes_.empty()) return true;
  std::uint32_t stack[96];  // depth-first: at most depth + 1 entries
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const std::uint32_t i = stack[--sp];
    const Node& n = nodes_[i];
    bool overlap = true;
    for (int k = 0; k < 3; ++k) overlap = overlap && double(n.lo[k]) <= hi[k] && double(n.hi[k]) >= lo[k];
    if (!overlap) continue;
    if (n.count > 0) {
      if (!visit(n.index, n.count)) return false;
    } else {
      stack[sp++] = n.index;
      stack[sp++] = i + 1;
    }
  }
  return true;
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
