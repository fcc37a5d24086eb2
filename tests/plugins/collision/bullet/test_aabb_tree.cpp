// The AABB tree's pruned queries for grown items (grown_segment_query,
// grown_nearest_query) against the plain best-first queries and against
// brute force: small balls on a sphere stand for triangles, grown by a probe
// radius r. The pruned queries must accept the same items with the same
// entries in the same order
// (so that a caller's ties fall the same way), find the brute-force first
// entry, and visit fewer leaves; started at a local root (AabbTree::local_root)
// it must visit the very same leaves.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "aabb_tree.hpp"
#include "segment_entry.hpp"
#include "shape.hpp"

using haptic::plugins::bullet::AabbTree;

namespace {

constexpr double kR = 1e-3;  // m, probe radius

struct Ball {
  Eigen::Vector3d c;
  double radius;
};

struct Visit {
  std::vector<int> accepted;  // items that lowered the bound, in order
  std::vector<double> entries;
  int leaves = 0;
};

// First entry of a + t u into the balls grown by kR, via `query`.
template <class Query>
Visit run(const std::vector<Ball>& balls, const std::vector<int>& order, const Eigen::Vector3d& a,
          const Eigen::Vector3d& u, double& best, Query&& query) {
  Visit v;
  query(best, [&](std::uint32_t first, std::uint32_t count, double& t_best) {
    ++v.leaves;
    for (std::uint32_t k = first; k < first + count; ++k) {
      const Ball& b = balls[std::size_t(order[k])];
      double t;
      if (haptic::plugins::bullet::enter_ball(a, u, b.c, b.radius + kR, t_best, t)) {
        t_best = t;
        v.accepted.push_back(int(k));
        v.entries.push_back(t);
      }
    }
  });
  return v;
}

// 3000 balls of 0.05-0.5 mm on a 2 cm sphere (about a mesh's density), in
// a tree of the caller's boxes: each ball's box grown by r and 1e-9 m, as the mesh's.
struct Scatter {
  std::vector<Ball> balls;
  AabbTree tree;
  std::vector<int> order;
};
Scatter scatter(std::mt19937_64& rng, std::uniform_real_distribution<double>& u) {
  Scatter s;
  std::vector<Eigen::AlignedBox3d> boxes;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Ball b{0.02 * d, 5e-5 + 4.5e-4 * (0.5 + 0.5 * u(rng))};
    s.balls.push_back(b);
    const Eigen::Vector3d g = Eigen::Vector3d::Constant(b.radius + kR + 1e-9);
    boxes.emplace_back(b.c - g, b.c + g);
  }
  s.tree.build(boxes, s.order, 4);
  return s;
}

}  // namespace

TEST_CASE("AABB tree: the pruned grown query, also from a local root, accepts exactly what the plain one does",
          "[bullet]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scatter s = scatter(rng, u);
  const std::vector<Ball>& balls = s.balls;
  const AabbTree& tree = s.tree;
  const std::vector<int>& order = s.order;
  int plain_leaves = 0, pruned_leaves = 0, hits = 0, deep_starts = 0;
  for (int q = 0; q < 1500; ++q) {
    // Segments from just outside the grown surface: short slides, long dives
    // toward the centre and a few passing by, from 1 um to 1 cm.
    const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d a = (0.02 + kR + 4e-4 * (0.5 + 0.5 * u(rng))) * d;
    const double len = std::pow(10.0, -6.0 + 4.0 * (0.5 + 0.5 * u(rng)));
    const Eigen::Vector3d dir = (Eigen::Vector3d(u(rng), u(rng), u(rng)) - (q % 3 == 0 ? 1.5 : 0.0) * d).normalized();
    const Eigen::Vector3d step = len * dir;
    const Eigen::Vector3d inv = haptic::plugins::bullet::safe_inverse(step);
    const double t_max = q % 5 == 0 ? 0.5 : 1.0;
    double best_plain = t_max, best_pruned = t_max;
    const Visit plain = run(balls, order, a, step, best_plain, [&](double& best, auto&& visit) {
      tree.segment_query(a, inv, best, visit);
    });
    const Visit pruned = run(balls, order, a, step, best_pruned, [&](double& best, auto&& visit) {
      tree.grown_segment_query(a, inv, step, kR, kR + 1e-10, best, visit);
    });
    // Started at the local root of a box around the segment: the same again.
    const Eigen::Vector3d e = a + t_max * step, room = Eigen::Vector3d::Constant(3e-4 * (q % 4));
    const std::uint32_t start = tree.local_root(a.cwiseMin(e) - room, a.cwiseMax(e) + room, 1e-9);
    double best_started = t_max;
    const Visit started = run(balls, order, a, step, best_started, [&](double& best, auto&& visit) {
      tree.grown_segment_query(a, inv, step, kR, kR + 1e-10, best, visit, start);
    });
    REQUIRE(started.accepted == pruned.accepted);
    REQUIRE(started.entries == pruned.entries);
    REQUIRE(started.leaves == pruned.leaves);
    deep_starts += start != 0 && start != AabbTree::kNone;
    // Brute force over every ball.
    double best_brute = t_max;
    int first = -1;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const Ball& b = balls[std::size_t(order[k])];
      double t;
      if (haptic::plugins::bullet::enter_ball(a, step, b.c, b.radius + kR, best_brute, t)) {
        best_brute = t;
        first = int(k);
      }
    }
    REQUIRE(pruned.accepted == plain.accepted);
    REQUIRE(pruned.entries == plain.entries);
    REQUIRE(best_pruned == best_plain);
    REQUIRE(best_pruned == best_brute);
    if (first >= 0) {
      REQUIRE(!pruned.accepted.empty());
      REQUIRE(pruned.accepted.back() == first);
      ++hits;
    }
    REQUIRE(pruned.leaves <= plain.leaves);
    plain_leaves += plain.leaves;
    pruned_leaves += pruned.leaves;
  }
  CHECK(hits > 150);
  CHECK(hits < 1350);
  CHECK(pruned_leaves < plain_leaves);
  CHECK(deep_starts > 500);
  // A box away from every ball: no start at all.
  CHECK(tree.local_root(Eigen::Vector3d::Constant(0.1), Eigen::Vector3d::Constant(0.2), 1e-9) == AabbTree::kNone);
}

TEST_CASE("AABB tree: the pruned grown nearest query finds what the plain one does, in the same order",
          "[bullet]") {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scatter s = scatter(rng, u);
  const std::vector<Ball>& balls = s.balls;
  const AabbTree& tree = s.tree;
  const std::vector<int>& order = s.order;
  int plain_leaves = 0, pruned_leaves = 0;
  for (int q = 0; q < 1500; ++q) {
    const Eigen::Vector3d x = (0.02 + 3e-3 * u(rng)) * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double start = q % 3 == 0 ? std::numeric_limits<double>::infinity() : kR * kR;  // any, or within r
    auto run_nearest = [&](bool pruned, int& leaves) {
      std::vector<int> accepted;
      double best = start;
      auto visit = [&](std::uint32_t first, std::uint32_t count, double& b2) {
        ++leaves;
        for (std::uint32_t k = first; k < first + count; ++k) {
          const Ball& b = balls[std::size_t(order[k])];
          const double d = std::max(0.0, (x - b.c).norm() - b.radius);
          if (d * d < b2) {
            b2 = d * d;
            accepted.push_back(int(k));
          }
        }
      };
      if (pruned) {
        tree.grown_nearest_query(x, kR, best, visit);
      } else {
        tree.nearest_query(x, best, visit);
      }
      return std::make_pair(accepted, best);
    };
    const auto plain = run_nearest(false, plain_leaves);
    const auto pruned = run_nearest(true, pruned_leaves);
    REQUIRE(pruned.first == plain.first);
    REQUIRE(pruned.second == plain.second);
    double brute = start;
    for (const Ball& b : balls) {
      const double d = std::max(0.0, (x - b.c).norm() - b.radius);
      brute = std::min(brute, d * d);
    }
    REQUIRE(pruned.second == brute);
  }
  CHECK(pruned_leaves < plain_leaves);
}
