#include "aabb_tree.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace haptic::plugins::bullet {

namespace {

// Float bounds that contain the double ones.
float down(double x) {
  float f = float(x);
  if (double(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float up(double x) {
  float f = float(x);
  if (double(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

}  // namespace

void AabbTree::build(const std::vector<Eigen::AlignedBox3d>& boxes, std::vector<int>& order, int leaf_size) {
  nodes_.clear();
  depth_ = 0;
  order.resize(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  if (boxes.empty()) return;
  std::vector<Eigen::Vector3d> centroids(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) centroids[i] = boxes[i].center();
  nodes_.reserve(2 * boxes.size() / std::max(1, leaf_size) + 2);
  build_range(boxes, centroids, order, 0, int(boxes.size()), std::max(1, leaf_size), 1);
}

std::uint32_t AabbTree::local_root(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double slack) const noexcept {
  // Whether the node's box comes within slack of [lo, hi].
  auto near = [&](const Node& n) {
    for (int i = 0; i < 3; ++i)
      if (double(n.hi[i]) < lo[i] - slack || double(n.lo[i]) > hi[i] + slack) return false;
    return true;
  };
  if (nodes_.empty() || !near(nodes_[0])) return kNone;
  std::uint32_t i = 0;
  while (nodes_[i].count == 0) {
    const bool l = near(nodes_[i + 1]), r = near(nodes_[nodes_[i].index]);
    if (l == r) break;  // a choice (or nothing below: the queries stop here too)
    i = l ? i + 1 : nodes_[i].index;
  }
  return i;
}

std::uint32_t AabbTree::build_range(const std::vector<Eigen::AlignedBox3d>& boxes,
                                    const std::vector<Eigen::Vector3d>& centroids, std::vector<int>& order,
                                    int begin, int end, int leaf_size, int level) {
  depth_ = std::max(depth_, level);
  const std::uint32_t self = std::uint32_t(nodes_.size());
  nodes_.push_back({});
  Eigen::AlignedBox3d box;
  Eigen::AlignedBox3d cbox;
  for (int k = begin; k < end; ++k) {
    box.extend(boxes[order[k]]);
    cbox.extend(centroids[order[k]]);
  }
  Node n{};
  for (int i = 0; i < 3; ++i) {
    n.lo[i] = down(box.min()[i]);
    n.hi[i] = up(box.max()[i]);
  }
  if (end - begin <= leaf_size) {
    n.index = std::uint32_t(begin);
    n.count = std::uint32_t(end - begin);
    nodes_[self] = n;
    return self;
  }
  int axis;
  (cbox.max() - cbox.min()).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&](int x, int y) { return centroids[x][axis] < centroids[y][axis]; });
  build_range(boxes, centroids, order, begin, mid, leaf_size, level + 1);
  n.index = build_range(boxes, centroids, order, mid, end, leaf_size, level + 1);
  n.count = 0;
  nodes_[self] = n;
  return self;
}

}  // namespace haptic::plugins::bullet
