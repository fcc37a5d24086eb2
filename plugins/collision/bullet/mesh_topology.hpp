#pragma once
// Which triangles of a mesh share vertices and edges (vertices welded by
// position, so a UV sphere's seam and poles join), whether the mesh is closed
// (every edge has exactly two triangles, traversed in opposite directions),
// and the angle-weighted pseudo-normals that decide whether a point is inside
// a closed mesh from its nearest surface point (Baerentzen & Aanaes 2005):
// x is inside iff (x - c) . N < 0, with c the nearest point and N the
// pseudo-normal of the face, edge or vertex c lies on.
#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace haptic::plugins::bullet {

struct MeshTopology {
  bool closed = false;
  // +1 when the windings face outward (positive signed volume), -1 inward.
  double orientation = 1.0;
  std::vector<std::array<int, 3>> tri_vertices;  // welded vertex of corner k
  std::vector<std::array<int, 3>> tri_edges;     // edge k joins corners k and (k + 1) % 3
  std::vector<Eigen::Vector3d> vertex_normals;   // angle-weighted sums of winding normals
  std::vector<Eigen::Vector3d> edge_normals;     // sums of the two winding normals
};

// `corners[i]` = the three corners of triangle i (non-degenerate). Corners
// closer than `weld_tol` (m) are one vertex.
MeshTopology build_topology(const std::vector<std::array<Eigen::Vector3d, 3>>& corners, double weld_tol);

}  // namespace haptic::plugins::bullet
