// Welding and topology of a triangle soup (mesh_topology.cpp) against what a
// UV sphere must give: its seam and poles join, V - E + F = 2, every edge has
// two faces, and a corner moved by less than the tolerance joins the vertex
// its exact copies join.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

#include "mesh_topology.hpp"

using haptic::plugins::bullet::build_topology;
using Corners = std::vector<std::array<Eigen::Vector3d, 3>>;

namespace {

// A UV sphere of radius r as a soup: every triangle carries its own copies
// of its corners, computed from (slice, stack) so repeats are bit-equal;
// `jitter` moves the corners of every third triangle by that much (m).
Corners uv_sphere(int slices, int stacks, double r, double jitter = 0.0) {
  const auto at = [&](int slice, int stack) {
    if (stack == 0) return Eigen::Vector3d(0, 0, r);
    if (stack == stacks) return Eigen::Vector3d(0, 0, -r);
    const double theta = std::numbers::pi * stack / stacks, phi = 2 * std::numbers::pi * (slice % slices) / slices;
    return Eigen::Vector3d(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi), r * std::cos(theta));
  };
  Corners soup;
  for (int i = 0; i < slices; ++i)
    for (int j = 0; j < stacks; ++j) {
      const Eigen::Vector3d a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
      if (j > 0) soup.push_back({a, b, d});
      if (j < stacks - 1) soup.push_back({b, c, d});
    }
  for (std::size_t t = 0; t < soup.size(); t += 3)
    for (auto& corner : soup[t]) corner += Eigen::Vector3d(jitter, -jitter, jitter) / std::sqrt(3.0);
  return soup;
}

std::size_t count_vertices(const haptic::plugins::bullet::MeshTopology& topo) {
  std::set<int> ids;
  for (const auto& tri : topo.tri_vertices) ids.insert(tri.begin(), tri.end());
  return ids.size();
}

}  // namespace

TEST_CASE("welding: a UV sphere's seam and poles join into S(T-1)+2 vertices, closed, V - E + F = 2") {
  const int slices = 24, stacks = 12;
  const double r = 0.05, tol = 1e-9;
  const auto topo = build_topology(uv_sphere(slices, stacks, r), tol);
  const std::size_t faces = topo.tri_vertices.size();
  CHECK(faces == std::size_t(2 * slices * (stacks - 1)));
  CHECK(count_vertices(topo) == std::size_t(slices * (stacks - 1) + 2));
  CHECK(topo.vertex_normals.size() == count_vertices(topo));
  const std::size_t edges = topo.edge_normals.size();
  CHECK(long(count_vertices(topo)) - long(edges) + long(faces) == 2);
  CHECK(topo.closed);
  CHECK(topo.orientation == 1.0);  // (south) x (east) is the outward normal: windings face out
}

TEST_CASE("welding: corners moved by less than the tolerance join the vertex of their exact copies") {
  const int slices = 16, stacks = 8;
  const double r = 0.05, tol = 1e-6;
  const Corners exact = uv_sphere(slices, stacks, r);
  const Corners moved = uv_sphere(slices, stacks, r, 0.4 * tol);
  const auto a = build_topology(exact, tol);
  const auto b = build_topology(moved, tol);
  CHECK(count_vertices(b) == count_vertices(a));
  CHECK(b.closed);
  // The same corners share a vertex in both: the partition of corners is the same.
  for (std::size_t t = 0; t < exact.size(); ++t)
    for (std::size_t u = t + 1; u < exact.size(); ++u)
      for (int k = 0; k < 3; ++k)
        for (int m = 0; m < 3; ++m)
          if (a.tri_vertices[t][std::size_t(k)] == a.tri_vertices[u][std::size_t(m)])
            REQUIRE(b.tri_vertices[t][std::size_t(k)] == b.tri_vertices[u][std::size_t(m)]);
}

TEST_CASE("welding: corners farther apart than the tolerance stay apart, and a sliver welded shut is not closed") {
  const double tol = 1e-3;
  // Two triangles sharing an edge, the second's copy of it 2 tol away: four
  // vertices become six; then a triangle whose corners lie within tol: a sliver.
  const Eigen::Vector3d p0(0, 0, 0), p1(1, 0, 0), p2(0, 1, 0), p3(1, 1, 0), off(0, 0, 2 * tol);
  const auto apart = build_topology({{p0, p1, p2}, {p1 + off, p3, p2 + off}}, tol);
  CHECK(count_vertices(apart) == 6);
  const auto joined = build_topology({{p0, p1, p2}, {p1 + off / 4, p3, p2 - off / 4}}, tol);
  CHECK(count_vertices(joined) == 4);
  CHECK(joined.tri_edges[0][1] == joined.tri_edges[1][2]);  // edge p1-p2 shared
  const auto sliver = build_topology({{p0, p1, p2}, {p0, p0 + off / 4, p3}, {p1, p3, p2}, {p0, p2, p3}}, tol);
  CHECK_FALSE(sliver.closed);
}
