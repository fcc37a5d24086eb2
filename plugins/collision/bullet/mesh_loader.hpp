#pragma once
// Triangle meshes from files: Wavefront OBJ (through tinyobjloader) and STL
// (ASCII or binary, read here). Faces with more than three corners are
// triangulated as fans.
#include <array>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

namespace haptic::plugins::bullet {

struct MeshData {
  std::vector<Eigen::Vector3d> vertices;        // file units
  std::vector<std::array<int, 3>> triangles;    // indices into vertices
};

// Throws std::runtime_error with the file name and what is wrong.
MeshData load_mesh(const std::filesystem::path& file);
MeshData load_obj(const std::filesystem::path& file);
MeshData load_stl(const std::filesystem::path& file);

}  // namespace haptic::plugins::bullet
