#include "objects.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <Eigen/SVD>

#include "haptic/config.hpp"
#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic::scene_files {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using schema::fail;
using schema::found;
using schema::Where;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kAny = 1e300;

// Every object's keys, before its shape's.
constexpr std::array kObjectKeys{
    ConfigKey{"name", ConfigType::string, "", "auto", "a name (auto = object<index>)"},
    ConfigKey{"shape", ConfigType::string, "", "",
              "one of plane, box, sphere, cylinder, capsule, convex_hull, mesh", -kAny, kAny,
              "plane|box|sphere|cylinder|capsule|convex_hull|mesh"},
    ConfigKey{"position", ConfigType::vector3, "m", "[0, 0, 0]", "the object frame's origin in the world"},
    ConfigKey{"rotation", ConfigType::json, "", "null", "the object frame's rotation: {axis, angle}"},
    ConfigKey{"material", ConfigType::json, "", "", "an object with stiffness, damping, friction"},
};
constexpr std::array kPlaneKeys{
    ConfigKey{"normal", ConfigType::vector3, "1", "[0, 1, 0]", "outward normal, object frame"},
};
constexpr std::array kBoxKeys{
    ConfigKey{"size", ConfigType::vector3, "m", "", "the full extents, 3 lengths", 0.0, kAny, "", true},
};
constexpr std::array kSphereKeys{
    ConfigKey{"radius", ConfigType::quantity, "m", "", "a length", 0.0, kAny, "", true},
};
constexpr std::array kCylinderKeys{
    ConfigKey{"radius", ConfigType::quantity, "m", "", "a length", 0.0, kAny, "", true},
    ConfigKey{"length", ConfigType::quantity, "m", "auto", "along the object's y axis (auto = unbounded)", 0.0,
              kInf, "", true},
};
constexpr std::array kCapsuleKeys{
    ConfigKey{"radius", ConfigType::quantity, "m", "", "a length", 0.0, kAny, "", true},
    ConfigKey{"length", ConfigType::quantity, "m", "", "the length of the cylindrical part", 0.0, kAny},
};
constexpr std::array kHullKeys{
    ConfigKey{"points", ConfigType::json, "", "", "at least 4 points"},
};
constexpr std::array kMeshKeys{
    ConfigKey{"file", ConfigType::string, "", "", "an OBJ or STL file, relative to the scene"},
    ConfigKey{"scale", ConfigType::json, "", "1", "file units to m: a number, or one unit's length (\"1 mm\")"},
};
constexpr std::array kMaterialKeys{
    ConfigKey{"stiffness", ConfigType::quantity, "N/m", "", "the surface stiffness, e.g. \"1 N/mm\"", 0.0},
    ConfigKey{"damping", ConfigType::quantity, "N*s/m", "0", "the surface's virtual damping", 0.0},
    ConfigKey{"friction", ConfigType::quantity, "1", "0", "Coulomb friction coefficient", 0.0},
};
constexpr std::array kRotationKeys{
    ConfigKey{"axis", ConfigType::vector3, "1", "", "the rotation axis, e.g. [0, 0, 1]"},
    ConfigKey{"angle", ConfigType::quantity, "rad", "", "the rotation angle, e.g. \"90 deg\""},
};

struct ShapeInfo {
  const char* name;
  ShapeType type;
  std::span<const ConfigKey> keys;  // beside kObjectKeys
};

constexpr std::array kShapes{
    ShapeInfo{"plane", ShapeType::plane, kPlaneKeys},
    ShapeInfo{"box", ShapeType::box, kBoxKeys},
    ShapeInfo{"sphere", ShapeType::sphere, kSphereKeys},
    ShapeInfo{"cylinder", ShapeType::cylinder, kCylinderKeys},
    ShapeInfo{"capsule", ShapeType::capsule, kCapsuleKeys},
    ShapeInfo{"convex_hull", ShapeType::convex_hull, kHullKeys},
    ShapeInfo{"mesh", ShapeType::mesh, kMeshKeys},
};

Config check(const json& value, std::span<const ConfigKey> keys, const Where& where, const std::string& what) {
  return validate_config(value, keys.data(), keys.size(), where.str(), what);
}

Eigen::Vector3d direction(const Eigen::Vector3d& v, const json& given, const Where& where) {
  if (!(v.norm() > 1e-12)) fail(where, "expected a non-zero direction, found " + found(given));
  return v.normalized();
}

Material material(const json& value, const Where& where) {
  if (!value.is_object())
    fail(where, "expected an object such as {\"stiffness\": \"1 N/mm\"}, found " + found(value));
  const Config c = check(value, kMaterialKeys, where, "a material");
  Material m;
  m.stiffness_N_per_m = c.number("stiffness");
  m.damping_N_s_per_m = c.number("damping");
  m.friction = c.number("friction");
  return m;
}

Eigen::Quaterniond rotation(const json& value, const Where& where) {
  if (!value.is_object())
    fail(where, "expected an object such as {\"axis\": [0, 0, 1], \"angle\": \"90 deg\"}, found " + found(value));
  const Config c = check(value, kRotationKeys, where, "a rotation");
  const Eigen::Vector3d axis = direction(c.vector("axis"), value["axis"], where / "axis");
  return Eigen::Quaterniond(Eigen::AngleAxisd(c.number("angle"), axis)).normalized();
}

std::vector<Eigen::Vector3d> hull_points(const json& value, const Where& where) {
  if (!value.is_array() || value.size() < 4)
    fail(where, "expected an array of at least 4 points (each 3 lengths), found " + found(value));
  static constexpr ConfigKey kPoint{"point", ConfigType::vector3, "m", "", "a vertex"};
  std::vector<Eigen::Vector3d> points;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < value.size(); ++i) {
    // One key table of one vector, so that a point gets the same messages as any key.
    const Where at = where / i;
    const json one = {{"point", value[i]}};
    try {
      points.push_back(validate_config(one, &kPoint, 1, at.str(), "a point").vector("point"));
    } catch (const SceneError& e) {
      std::string text = e.what();  // "...N.point: ..." -> "...N: ..."
      const std::string inner = at.str() + ".point";
      if (text.starts_with(inner)) text = at.str() + text.substr(inner.size());
      throw SceneError(text);
    }
    mean += points.back();
  }
  mean /= static_cast<double>(points.size());
  // The hull has a volume only when the points span three directions.
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::Matrix3d>(scatter).singularValues();
  if (!(s[2] > 1e-12 * s[0]) || !(s[0] > 0.0))
    fail(where, "the points lie on a plane, a line or a point; a convex hull needs volume");
  return points;
}

// File units to metres: a number (0.001), or the length of one file unit ("1 mm").
double mesh_scale(const json& value, const Where& where) {
  double scale = 0.0;
  bool read = false;
  for (const char* unit : {"1", "m"}) {
    try {
      scale = to_si(value, unit, where.str());
      read = true;
      break;
    } catch (const UnitError&) {
    }
  }
  if (!read || !std::isfinite(scale) || !(scale > 0.0))
    fail(where, "expected a scale > 0 (a number, or the length of one file unit such as \"1 mm\"), "
                "found " + found(value));
  return scale;
}

fs::path mesh_file(const std::string& file, const Where& where, const fs::path& scene_dir) {
  std::string extension = fs::path(file).extension().string();
  for (auto& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".obj" && extension != ".stl")
    fail(where, "expected an OBJ or STL file (.obj, .stl), found \"" + file + "\"");
  const fs::path path = (fs::path(file).is_absolute() ? fs::path(file) : scene_dir / file).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    fail(where, "cannot find mesh file \"" + file + "\" (looked for " + path.string() + ")");
  return path;
}

}  // namespace

SceneObject scene_object(const json& value, std::size_t index, const Where& where, const fs::path& scene_dir) {
  if (!value.is_object())
    fail(where, "expected an object such as {\"shape\": \"plane\", ...}, found " + found(value));
  // The shape first: it decides which keys the object may have.
  const auto shape_value = value.find("shape");
  if (shape_value == value.end())
    fail(where / "shape", std::string("required key is missing (") + kObjectKeys[1].description + ")");
  const std::string shape_name =
      validate_config(json{{"shape", *shape_value}}, &kObjectKeys[1], 1, where.str(), "an object").string("shape");
  const ShapeInfo& shape = *std::find_if(kShapes.begin(), kShapes.end(),
                                         [&](const ShapeInfo& s) { return shape_name == s.name; });
  std::vector<ConfigKey> keys(kObjectKeys.begin(), kObjectKeys.end());
  keys.insert(keys.end(), shape.keys.begin(), shape.keys.end());
  const Config c = validate_config(value, keys.data(), keys.size(), where.str(),
                                   schema::with_article(shape_name) + " object");

  SceneObject object;
  object.name = c.has("name") ? c.string("name") : "object" + std::to_string(index);
  object.shape = shape.type;
  object.position_m = c.vector("position");
  if (c.has("rotation")) object.orientation = rotation(c.raw("rotation"), where / "rotation");
  object.material = material(c.raw("material"), where / "material");
  switch (object.shape) {
    case ShapeType::plane:
      object.normal = direction(c.vector("normal"), value.value("normal", json::array({0, 1, 0})), where / "normal");
      break;
    case ShapeType::box:
      object.half_extents_m = 0.5 * c.vector("size");
      break;
    case ShapeType::sphere:
      object.radius_m = c.number("radius");
      break;
    case ShapeType::cylinder:
      object.radius_m = c.number("radius");
      object.length_m = c.number_or("length", kInf);
      break;
    case ShapeType::capsule:
      object.radius_m = c.number("radius");
      object.length_m = c.number("length");
      break;
    case ShapeType::convex_hull:
      object.points_m = hull_points(c.raw("points"), where / "points");
      break;
    case ShapeType::mesh:
      object.mesh_file = mesh_file(c.string("file"), where / "file", scene_dir);
      object.mesh_scale = mesh_scale(c.raw("scale"), where / "scale");
      break;
  }
  return object;
}

std::optional<ConfigKey> object_key(ShapeType shape, std::string_view path) {
  if (path.starts_with("material.")) return find_key(kMaterialKeys, path.substr(9));
  if (path.starts_with("rotation.")) return find_key(kRotationKeys, path.substr(9));
  if (auto key = find_key(kObjectKeys, path)) return key;
  for (const auto& s : kShapes)
    if (s.type == shape) return find_key(s.keys, path);
  return std::nullopt;
}

}  // namespace haptic::scene_files

namespace haptic {

const char* shape_name(ShapeType shape) {
  for (const auto& s : scene_files::kShapes)
    if (s.type == shape) return s.name;
  return "unknown";
}

}  // namespace haptic
