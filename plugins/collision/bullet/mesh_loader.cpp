#include "mesh_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <tiny_obj_loader.h>

namespace haptic::plugins::bullet {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error(file.string() + ": " + what);
}

}  // namespace

MeshData load_mesh(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) fail(file, "file not found");
  const std::string ext = lower(file.extension().string());
  MeshData mesh;
  if (ext == ".obj") {
    mesh = load_obj(file);
  } else if (ext == ".stl") {
    mesh = load_stl(file);
  } else {
    fail(file, "unknown mesh format '" + ext + "' (expected .obj or .stl)");
  }
  if (mesh.triangles.empty()) fail(file, "the mesh has no triangles");
  return mesh;
}

MeshData load_obj(const std::filesystem::path& file) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file.string(), config)) fail(file, "cannot read OBJ: " + reader.Error());
  const auto& attrib = reader.GetAttrib();
  MeshData mesh;
  mesh.vertices.reserve(attrib.vertices.size() / 3);
  for (std::size_t i = 0; i + 2 < attrib.vertices.size(); i += 3)
    mesh.vertices.emplace_back(attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]);
  const int nv = int(mesh.vertices.size());
  for (const auto& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (const auto corners : shape.mesh.num_face_vertices) {
      for (unsigned k = 1; k + 1 < corners; ++k) {
        const std::array<int, 3> t{shape.mesh.indices[offset].vertex_index,
                                   shape.mesh.indices[offset + k].vertex_index,
                                   shape.mesh.indices[offset + k + 1].vertex_index};
        for (int v : t)
          if (v < 0 || v >= nv) fail(file, "face refers to a missing vertex");
        mesh.triangles.push_back(t);
      }
      offset += corners;
    }
  }
  return mesh;
}

MeshData load_stl(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "cannot open");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  MeshData mesh;
  // Binary: 80-byte header, uint32 count, 50 bytes per triangle. Some binary
  // files start with "solid" too, so the size decides.
  if (bytes.size() >= 84) {
    std::uint32_t count;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (bytes.size() == 84 + std::size_t(count) * 50) {
      mesh.vertices.reserve(std::size_t(count) * 3);
      for (std::uint32_t i = 0; i < count; ++i) {
        const char* rec = bytes.data() + 84 + std::size_t(i) * 50 + 12;  // skip the normal
        for (int k = 0; k < 3; ++k) {
          float v[3];
          std::memcpy(v, rec + 12 * k, 12);
          mesh.vertices.emplace_back(v[0], v[1], v[2]);
        }
        const int b = int(3 * i);
        mesh.triangles.push_back({b, b + 1, b + 2});
      }
      return mesh;
    }
  }
  std::istringstream text(bytes);
  std::string word;
  if (!(text >> word) || lower(word) != "solid") fail(file, "neither binary STL (size mismatch) nor ASCII STL");
  std::vector<Eigen::Vector3d> facet;
  std::size_t line_facets = 0;
  while (text >> word) {
    word = lower(word);
    if (word == "vertex") {
      Eigen::Vector3d v;
      if (!(text >> v.x() >> v.y() >> v.z())) fail(file, "bad vertex in facet " + std::to_string(line_facets + 1));
      facet.push_back(v);
    } else if (word == "endloop") {
      if (facet.size() < 3) fail(file, "facet " + std::to_string(line_facets + 1) + " has fewer than 3 vertices");
      const int b = int(mesh.vertices.size());
      mesh.vertices.insert(mesh.vertices.end(), facet.begin(), facet.end());
      for (std::size_t k = 1; k + 1 < facet.size(); ++k) mesh.triangles.push_back({b, b + int(k), b + int(k) + 1});
      facet.clear();
      ++line_facets;
    }
  }
  return mesh;
}

}  // namespace haptic::plugins::bullet
