#include "mesh_topology.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace haptic::plugins::bullet {

namespace {

// FNV-1a over three 64-bit words: a grid cell, or a position's bits.
struct TripleHash {
  template <class Word>
  std::size_t operator()(const std::array<Word, 3>& k) const noexcept {
    std::uint64_t h = 1469598103934665603ull;
    for (Word v : k) h = (h ^ std::uint64_t(v)) * 1099511628211ull;
    return std::size_t(h);
  }
};

// Bit patterns of a position's coordinates: the key of an exact repeat.
using PositionBits = std::array<std::uint64_t, 3>;

PositionBits bits_of(const Eigen::Vector3d& p) {
  return {std::bit_cast<std::uint64_t>(p.x()), std::bit_cast<std::uint64_t>(p.y()), std::bit_cast<std::uint64_t>(p.z())};
}

struct EdgeHash {
  std::size_t operator()(std::uint64_t k) const noexcept { return std::size_t(k * 0x9E3779B97F4A7C15ull); }
};

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

MeshTopology build_topology(const std::vector<std::array<Eigen::Vector3d, 3>>& corners, double weld_tol) {
  MeshTopology topo;
  const std::size_t n = corners.size();
  topo.tri_vertices.resize(n);
  topo.tri_edges.resize(n);
  // Weld: a grid of cells of size weld_tol; a corner joins a vertex within
  // weld_tol in its own or a neighbouring cell. No two vertices lie within
  // weld_tol of each other (the later one would have joined the earlier), so
  // a corner at exactly a vertex's position has that vertex as its only
  // candidate: one lookup for the corners an indexed mesh repeats, instead of
  // up to 27 cells.
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, TripleHash> cells;
  std::unordered_map<PositionBits, int, TripleHash> at_vertex;
  std::vector<Eigen::Vector3d> positions;
  auto cell_of = [&](const Eigen::Vector3d& p) {
    return std::array<std::int64_t, 3>{std::int64_t(std::floor(p.x() / weld_tol)),
                                       std::int64_t(std::floor(p.y() / weld_tol)),
                                       std::int64_t(std::floor(p.z() / weld_tol))};
  };
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = corners[t][std::size_t(k)];
      if (const auto exact = at_vertex.find(bits_of(p)); exact != at_vertex.end()) {
        topo.tri_vertices[t][std::size_t(k)] = exact->second;
        continue;
      }
      const auto c = cell_of(p);
      int found = -1;
      for (int dx = -1; dx <= 1 && found < 0; ++dx)
        for (int dy = -1; dy <= 1 && found < 0; ++dy)
          for (int dz = -1; dz <= 1 && found < 0; ++dz) {
            const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == cells.end()) continue;
            for (int v : it->second)
              if ((positions[std::size_t(v)] - p).norm() <= weld_tol) {
                found = v;
                break;
              }
          }
      if (found < 0) {
        found = int(positions.size());
        positions.push_back(p);
        cells[c].push_back(found);
        at_vertex.emplace(bits_of(p), found);
      }
      topo.tri_vertices[t][std::size_t(k)] = found;
    }
  // Edges: key (lower id, higher id); count and direction balance.
  std::unordered_map<std::uint64_t, int, EdgeHash> edge_ids;
  std::vector<int> uses, balance;
  bool manifold = true;
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = topo.tri_vertices[t][std::size_t(k)], b = topo.tri_vertices[t][std::size_t((k + 1) % 3)];
      if (a == b) manifold = false;  // welded into a sliver
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b));
      auto [it, inserted] = edge_ids.try_emplace(key, int(uses.size()));
      if (inserted) {
        uses.push_back(0);
        balance.push_back(0);
      }
      ++uses[std::size_t(it->second)];
      balance[std::size_t(it->second)] += a < b ? 1 : -1;
      topo.tri_edges[t][std::size_t(k)] = it->second;
    }
  topo.closed = manifold && n >= 4;
  for (std::size_t e = 0; e < uses.size() && topo.closed; ++e)
    if (uses[e] != 2 || balance[e] != 0) topo.closed = false;
  // Pseudo-normals from the winding normals, and the orientation.
  topo.vertex_normals.assign(positions.size(), Eigen::Vector3d::Zero());
  topo.edge_normals.assign(uses.size(), Eigen::Vector3d::Zero());
  double volume6 = 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    const auto& p = corners[t];
    const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    volume6 += p[0].dot(p[1].cross(p[2]));
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& here = p[std::size_t(k)];
      const double angle = angle_between(p[std::size_t((k + 1) % 3)] - here, p[std::size_t((k + 2) % 3)] - here);
      topo.vertex_normals[std::size_t(topo.tri_vertices[t][std::size_t(k)])] += angle * normal;
      topo.edge_normals[std::size_t(topo.tri_edges[t][std::size_t(k)])] += normal;
    }
  }
  topo.orientation = volume6 < 0.0 ? -1.0 : 1.0;
  return topo;
}

}  // namespace haptic::plugins::bullet
