#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include <Eigen/SVD>
#include <boost/dll/runtime_symbol_info.hpp>

#include "haptic/errors.hpp"
#include "haptic/scene.hpp"
#include "haptic/units.hpp"

namespace haptic {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Keys any object of a scene may carry for people; never read.
bool is_documentation_key(const std::string& key) {
  return key == "description" || key == "comment" || key == "notes" || key == "source" ||
         key == "sources" || key.starts_with("_");
}

std::string join(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

// How a value is shown after "found": strings quoted, containers by type and
// a shortened dump, so a message stays one readable line.
std::string found(const json& v) {
  std::string text = v.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  if (v.is_array()) return "an array " + text;
  if (v.is_object()) return "an object " + text;
  return text;
}

std::string with_article(const std::string& noun) {
  const bool vowel = !noun.empty() && std::strchr("aeiou", noun.front()) != nullptr;
  return (vowel ? "an " : "a ") + noun;
}

// Edit distance, for "did you mean" hints on misspelt keys.
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string suggestion(const std::string& key, const std::vector<std::string>& known) {
  for (const auto& k : known)
    if (distance(key, k) <= 2 && key.size() > 2) return "; did you mean \"" + k + "\"?";
  return "";
}

// "FILE: a.b.c" — where a value is, for messages.
struct Where {
  std::string file;  // as given by the user
  std::string path;  // JSON path, "" for the document itself
  std::string str() const { return path.empty() ? file : file + ": " + path; }
  Where operator/(const std::string& key) const { return {file, path.empty() ? key : path + "." + key}; }
  Where operator/(std::size_t index) const { return *this / std::to_string(index); }
};

[[noreturn]] void fail(const Where& where, const std::string& what) {
  throw SceneError(where.str() + ": " + what);
}

// Refuses keys outside `known` (documentation keys pass).
void check_keys(const json& object, const std::vector<std::string>& known, const Where& where,
                const std::string& what) {
  for (const auto& [key, value] : object.items()) {
    if (is_documentation_key(key)) continue;
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    fail(where / key, "unknown key for " + what + suggestion(key, known) + " (known keys: " +
                          join(known) + ")");
  }
}

// --- reading files ---------------------------------------------------------

std::string read_text(const fs::path& file, const std::string& display, const char* what) {
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw SceneError(display + ": cannot open " + what + " (" + std::strerror(EISDIR) + ")");
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const int error = errno ? errno : ENOENT;
    throw SceneError(display + ": cannot open " + what + " (" + std::strerror(error) + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(display + ": cannot read " + what);
  return text.str();
}

// nlohmann reports the byte offset of the last character it read (1-based);
// turn it into the line and column an editor shows.
std::string syntax_error(const std::string& display, const std::string& text,
                         const json::parse_error& e) {
  const std::size_t offset = std::min<std::size_t>(e.byte ? e.byte - 1 : 0, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  const std::size_t column = offset - line_start + 1;
  // what() is "[json.exception.parse_error.101] parse error at line L, column C: syntax error while ...".
  std::string what = e.what();
  if (const auto colon = what.find(": "); what.starts_with("[json.exception") && colon != std::string::npos)
    what = what.substr(colon + 2);
  if (what.starts_with("syntax error ")) what = what.substr(13);
  return display + ":" + std::to_string(line) + ":" + std::to_string(column) + ": syntax error: " +
         what;
}

// JSON keeps the last of two equal keys in an object; in a scene that is a
// silent typo ("stiffness" written twice), so the parse refuses it. Follows
// the parser's events to know the JSON path of the object.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(std::string display) : display_(std::move(display)) {}

  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        if (!frames_.empty() && frames_.back().array)
          path_.push_back(std::to_string(frames_.back().next_index++));
        frames_.push_back({event == E::array_start, 0, {}});
        break;
      case E::key: {
        const std::string key = parsed.get<std::string>();
        if (!frames_.back().keys.insert(key).second) {
          path_.push_back(key);
          throw SceneError(display_ + ": " + join(path_, ".") +
                           ": duplicate key (JSON would keep only the last value)");
        }
        path_.push_back(key);
        break;
      }
      case E::value:
        if (frames_.empty()) break;  // a document that is a single value
        if (frames_.back().array)
          ++frames_.back().next_index;
        else
          path_.pop_back();
        break;
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        if (!frames_.empty()) path_.pop_back();  // the key or index of the finished container
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array;
    std::size_t next_index;
    std::set<std::string> keys;
  };
  std::string display_;
  std::vector<Frame> frames_;
  std::vector<std::string> path_;
};

json read_json(const fs::path& file, const std::string& display, const char* what) {
  const std::string text = read_text(file, display, what);
  try {
    return json::parse(text, DuplicateKeyCheck(display), /*allow_exceptions=*/true,
                       /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    throw SceneError(syntax_error(display, text, e));
  } catch (const json::out_of_range& e) {
    // The parser's only one (406): a number beyond a double, e.g. 1e999,
    // reported without its place; the first occurrence of it gives the line.
    const std::string what = e.what();
    const auto open = what.find('\'');
    const auto close = what.rfind('\'');
    const std::string number =
        open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const std::size_t at = number.empty() ? std::string::npos : text.find(number);
    const std::string place =
        at == std::string::npos ? "" : ":" + std::to_string(1 + std::count(text.begin(), text.begin() + at, '\n'));
    throw SceneError(display + place + ": the number " + number +
                     " is too large for a double (at most about 1.8e308)");
  }
}

// --- values ----------------------------------------------------------------

enum class Bound { any, non_negative, positive };

double quantity(const json& value, std::string_view unit, const Where& where,
                Bound bound = Bound::any, bool allow_infinite = false) {
  double v = 0.0;
  try {
    v = to_si(value, unit, where.str());
  } catch (const UnitError& e) {
    throw SceneError(e.what());
  }
  const bool finite_ok = allow_infinite ? !std::isnan(v) : std::isfinite(v);
  const bool bound_ok =
      bound == Bound::any || (bound == Bound::positive ? v > 0.0 : v >= 0.0);
  if (finite_ok && bound_ok) return v;
  const std::string limit = bound == Bound::positive       ? " > 0"
                            : bound == Bound::non_negative ? " >= 0"
                                                           : "";
  const std::string kind = describe_dimension(parse_dimension(unit));
  fail(where, "expected " + with_article((finite_ok ? "" : "finite ") + kind) + limit +
                  ", found " + found(value));
}

Eigen::Vector3d vector3(const json& value, std::string_view unit, const Where& where,
                        Bound bound = Bound::any) {
  const std::string kind = describe_dimension(parse_dimension(unit));
  const auto space = kind.find(" (");
  const std::string plural = space == std::string::npos ? "numbers" : kind.substr(0, space) + "s" + kind.substr(space);
  if (!value.is_array() || value.size() != 3)
    fail(where, "expected an array of 3 " + plural + ", found " + found(value));
  Eigen::Vector3d out;
  for (std::size_t i = 0; i < 3; ++i) out[static_cast<Eigen::Index>(i)] = quantity(value[i], unit, where / i, bound);
  return out;
}

Eigen::Vector3d direction(const json& value, const Where& where) {
  const Eigen::Vector3d v = vector3(value, "1", where);
  if (!(v.norm() > 1e-12)) fail(where, "expected a non-zero direction, found " + found(value));
  return v.normalized();
}

std::string string_value(const json& value, const Where& where, const std::string& what) {
  if (!value.is_string()) fail(where, "expected " + what + ", found " + found(value));
  return value.get<std::string>();
}

// --- device profiles -------------------------------------------------------

fs::path installed_devices_dir() {
  const fs::path library = boost::dll::this_line_location().string();
  return (library.parent_path() / HAPTIC_DATA_RELATIVE_TO_LIB / "devices").lexically_normal();
}

std::vector<fs::path> profile_candidates(const std::string& name, const fs::path& scene_dir) {
  const fs::path base = fs::absolute(scene_dir);
  std::vector<fs::path> out;
  auto add = [&](const fs::path& p) {
    const fs::path normal = fs::absolute(p).lexically_normal();
    if (std::find(out.begin(), out.end(), normal) == out.end()) out.push_back(normal);
  };
  if (name.find('/') != std::string::npos || name.ends_with(".json")) {
    const fs::path p(name);
    add(p.is_absolute() ? p : base / p);
    return out;
  }
  const std::string file = name + ".json";
  if (const char* env = std::getenv("HAPTIC_DEVICE_PATH")) {
    std::stringstream dirs(env);
    std::string dir;
    while (std::getline(dirs, dir, ':'))
      if (!dir.empty()) add(fs::path(dir) / file);
  }
  for (fs::path dir = base.lexically_normal();; dir = dir.parent_path()) {
    add(dir / "devices" / file);
    if (dir == dir.parent_path()) break;
  }
  add(installed_devices_dir() / file);
  add(fs::path(HAPTIC_SOURCE_DEVICES_DIR) / file);
  return out;
}

std::optional<fs::path> locate_profile(const std::string& name, const fs::path& scene_dir,
                                       std::string& message) {
  const auto candidates = profile_candidates(name, scene_dir);
  std::error_code ec;
  for (const auto& c : candidates)
    if (fs::is_regular_file(c, ec)) return c;
  std::vector<std::string> places;
  for (const auto& c : candidates) places.push_back(c.string());
  const bool by_name = name.find('/') == std::string::npos && !name.ends_with(".json");
  message = "cannot find device profile \"" + name + "\" (looked for: " + join(places) +
            (by_name ? "; $HAPTIC_DEVICE_PATH adds folders" : "") + ")";
  return std::nullopt;
}

// Puts the profile's keys under a device section (at `json_path` in the
// document: "device" or "devices.1.device"); the section's own keys win.
void merge_profile_into(json& section, const std::string& json_path, const std::string& file,
                        const fs::path& scene_dir) {
  if (!section.is_object()) return;
  const auto profile = section.find("profile");
  if (profile == section.end() || profile->is_null()) return;  // null: --set device.profile=null
  const Where where{file, json_path + ".profile"};
  const std::string name =
      string_value(*profile, where, "the name of a device profile or a path to one (a string)");
  if (name.empty()) fail(where, "expected the name of a device profile, found \"\"");
  std::string message;
  const auto path = locate_profile(name, scene_dir, message);
  if (!path) fail(where, message);
  const std::string display = path->string();
  json merged = read_json(*path, display, "device profile");
  if (!merged.is_object())
    throw SceneError(display + ": expected a JSON object of device keys, found " + found(merged));
  for (const char* key : {"plugin", "profile"})
    if (merged.contains(key))
      throw SceneError(display + ": " + key +
                       ": not allowed in a device profile (the scene's device section chooses "
                       "the plugin and the profile)");
  for (const auto& [key, value] : section.items()) merged[key] = value;
  section = std::move(merged);
}

// The scene's device section, or each of its "devices".
void merge_profile(json& document, const std::string& file, const fs::path& scene_dir) {
  if (const auto device = document.find("device"); device != document.end())
    merge_profile_into(*device, "device", file, scene_dir);
  const auto devices = document.find("devices");
  if (devices == document.end() || !devices->is_array()) return;
  for (std::size_t i = 0; i < devices->size(); ++i) {
    json& entry = (*devices)[i];
    if (!entry.is_object()) continue;
    if (const auto device = entry.find("device"); device != entry.end())
      merge_profile_into(*device, "devices." + std::to_string(i) + ".device", file, scene_dir);
  }
}

// --- overrides -------------------------------------------------------------

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

std::string override_path(const std::string& assignment) {
  const auto eq = assignment.find('=');
  return eq == std::string::npos ? std::string() : trim(assignment.substr(0, eq));
}

// device.profile or devices.N.device.profile: applied before the profiles merge.
bool is_profile_override(const std::string& assignment) {
  const std::string path = override_path(assignment);
  return path == "device.profile" || (path.starts_with("devices.") && path.ends_with(".device.profile"));
}

// --- sections --------------------------------------------------------------

// A plugin section (`value`, null when absent) at `where`; `kind` is
// "device", "collision" or "stabilizer".
PluginSection plugin_section_at(const json* value, const Where& where, const char* kind,
                                const char* example) {
  if (!value || value->is_null())
    fail(where, std::string("required section is missing (an object such as ") + example + ")");
  const json* it = value;
  if (!it->is_object())
    fail(where, std::string("expected an object such as ") + example + ", found " + found(*it));
  const auto plugin = it->find("plugin");
  if (plugin == it->end())
    fail(where / "plugin", std::string("required key is missing (the name of the ") + kind +
                               " plugin; `haptic plugins` lists them)");
  PluginSection section;
  section.plugin = string_value(*plugin, where / "plugin", "a plugin name (a string)");
  if (section.plugin.empty()) fail(where / "plugin", "expected a plugin name, found \"\"");
  section.where = where.str();
  for (const auto& [name, value] : it->items())
    if (name != "plugin" && name != "profile" && !is_documentation_key(name))
      section.config[name] = value;
  return section;
}

PluginSection plugin_section(const json& document, const char* key, const std::string& file,
                             const char* example) {
  const auto it = document.find(key);
  return plugin_section_at(it == document.end() ? nullptr : &*it, Where{file, key}, key, example);
}

struct ShapeInfo {
  const char* name;
  ShapeType type;
  std::vector<std::string> keys;  // beside the common ones
};

const std::vector<ShapeInfo>& shapes() {
  static const std::vector<ShapeInfo> list{
      {"plane", ShapeType::plane, {"normal"}},
      {"box", ShapeType::box, {"size"}},
      {"sphere", ShapeType::sphere, {"radius"}},
      {"cylinder", ShapeType::cylinder, {"radius", "length"}},
      {"capsule", ShapeType::capsule, {"radius", "length"}},
      {"convex_hull", ShapeType::convex_hull, {"points"}},
      {"mesh", ShapeType::mesh, {"file", "scale"}},
  };
  return list;
}

const json* find(const json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const json& required(const json& object, const char* key, const Where& where, const std::string& what) {
  const json* v = find(object, key);
  if (!v) fail(where / key, "required key is missing (" + what + ")");
  return *v;
}

Material material(const json& value, const Where& where) {
  if (!value.is_object())
    fail(where, "expected an object such as {\"stiffness\": \"1 N/mm\"}, found " + found(value));
  check_keys(value, {"stiffness", "damping", "friction"}, where, "a material");
  Material m;
  m.stiffness_N_per_m = quantity(required(value, "stiffness", where, "the surface stiffness, e.g. \"1 N/mm\""),
                                 "N/m", where / "stiffness", Bound::non_negative);
  if (const json* v = find(value, "damping"))
    m.damping_N_s_per_m = quantity(*v, "N*s/m", where / "damping", Bound::non_negative);
  if (const json* v = find(value, "friction"))
    m.friction = quantity(*v, "1", where / "friction", Bound::non_negative);
  return m;
}

Eigen::Quaterniond rotation(const json& value, const Where& where) {
  if (!value.is_object())
    fail(where, "expected an object such as {\"axis\": [0, 0, 1], \"angle\": \"90 deg\"}, found " +
                    found(value));
  check_keys(value, {"axis", "angle"}, where, "a rotation");
  const Eigen::Vector3d axis =
      direction(required(value, "axis", where, "the rotation axis, e.g. [0, 0, 1]"), where / "axis");
  const double angle = quantity(required(value, "angle", where, "the rotation angle, e.g. \"90 deg\""),
                                "rad", where / "angle");
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)).normalized();
}

std::vector<Eigen::Vector3d> hull_points(const json& value, const Where& where) {
  if (!value.is_array() || value.size() < 4)
    fail(where, "expected an array of at least 4 points (each 3 lengths), found " + found(value));
  std::vector<Eigen::Vector3d> points;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < value.size(); ++i) {
    points.push_back(vector3(value[i], "m", where / i));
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

SceneObject scene_object(const json& value, std::size_t index, const Where& where,
                         const fs::path& scene_dir) {
  if (!value.is_object())
    fail(where, "expected an object such as {\"shape\": \"plane\", ...}, found " + found(value));
  SceneObject object;
  object.name = "object" + std::to_string(index);
  if (const json* v = find(value, "name")) object.name = string_value(*v, where / "name", "a string");

  std::vector<std::string> names;
  for (const auto& s : shapes()) names.push_back(s.name);
  const json& shape_value = required(value, "shape", where, "one of " + join(names));
  const std::string shape_name = string_value(shape_value, where / "shape", "a shape name (one of " + join(names) + ")");
  const auto shape = std::find_if(shapes().begin(), shapes().end(),
                                  [&](const ShapeInfo& s) { return shape_name == s.name; });
  if (shape == shapes().end())
    fail(where / "shape", "expected one of " + join(names) + ", found " + found(shape_value));
  object.shape = shape->type;

  std::vector<std::string> keys{"name", "shape", "position", "rotation", "material"};
  keys.insert(keys.end(), shape->keys.begin(), shape->keys.end());
  check_keys(value, keys, where, with_article(shape_name) + " object");

  if (const json* v = find(value, "position")) object.position_m = vector3(*v, "m", where / "position");
  if (const json* v = find(value, "rotation")) object.orientation = rotation(*v, where / "rotation");
  object.material = material(required(value, "material", where, "an object with stiffness, damping, friction"),
                             where / "material");

  switch (object.shape) {
    case ShapeType::plane:
      if (const json* v = find(value, "normal")) object.normal = direction(*v, where / "normal");
      break;
    case ShapeType::box:
      object.half_extents_m =
          0.5 * vector3(required(value, "size", where, "the full extents, 3 lengths"), "m", where / "size",
                        Bound::positive);
      break;
    case ShapeType::sphere:
      object.radius_m = quantity(required(value, "radius", where, "a length"), "m", where / "radius",
                                 Bound::positive);
      break;
    case ShapeType::cylinder:
      object.radius_m = quantity(required(value, "radius", where, "a length"), "m", where / "radius",
                                 Bound::positive);
      if (const json* v = find(value, "length"))
        object.length_m = quantity(*v, "m", where / "length", Bound::positive, /*allow_infinite=*/true);
      break;
    case ShapeType::capsule:
      object.radius_m = quantity(required(value, "radius", where, "a length"), "m", where / "radius",
                                 Bound::positive);
      object.length_m = quantity(required(value, "length", where, "the length of the cylindrical part"),
                                 "m", where / "length", Bound::non_negative);
      break;
    case ShapeType::convex_hull:
      object.points_m = hull_points(required(value, "points", where, "at least 4 points"), where / "points");
      break;
    case ShapeType::mesh: {
      const std::string file =
          string_value(required(value, "file", where, "an OBJ or STL file, relative to the scene"),
                       where / "file", "a file name (a string)");
      std::string extension = fs::path(file).extension().string();
      for (auto& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (extension != ".obj" && extension != ".stl")
        fail(where / "file", "expected an OBJ or STL file (.obj, .stl), found \"" + file + "\"");
      const fs::path path = (fs::path(file).is_absolute() ? fs::path(file) : scene_dir / file).lexically_normal();
      std::error_code ec;
      if (!fs::is_regular_file(path, ec))
        fail(where / "file", "cannot find mesh file \"" + file + "\" (looked for " + path.string() + ")");
      object.mesh_file = path;
      if (const json* v = find(value, "scale")) object.mesh_scale = mesh_scale(*v, where / "scale");
      break;
    }
  }
  return object;
}

}  // namespace

// --- public ------------------------------------------------------------------

fs::path find_device_profile(const std::string& name, const fs::path& scene_dir) {
  std::string message;
  const auto path = locate_profile(name, scene_dir, message);
  if (!path) throw SceneError(message);
  return *path;
}

void apply_override(json& document, const std::string& assignment, const std::string& file) {
  const auto eq = assignment.find('=');
  const std::string path = eq == std::string::npos ? std::string() : trim(assignment.substr(0, eq));
  if (path.empty())
    throw SceneError(file + ": --set \"" + assignment +
                     "\": expected PATH=VALUE, e.g. device.damping=1.0 or stabilizer.kv=\"0.8 N/mm\"");
  const std::string text = assignment.substr(eq + 1);
  json value;
  try {
    value = json::parse(text);
  } catch (const json::exception&) {
    value = text;  // "0.8 N/mm", a plugin name, ...
  }
  const std::string prefix = file + ": --set " + path + ": ";
  std::vector<std::string> parts;
  {
    std::stringstream in(path);
    std::string part;
    while (std::getline(in, part, '.')) parts.push_back(part);
    if (path.back() == '.') parts.emplace_back();
  }
  json* node = &document;
  std::string walked;  // the path of *node
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    const std::string here = walked.empty() ? part : walked + "." + part;
    const std::string parent = walked.empty() ? "the document" : walked;
    if (part.empty()) throw SceneError(prefix + "empty component in the path");
    if (node->is_object()) {
      if (last) {
        (*node)[part] = std::move(value);
        return;
      }
      const auto it = node->find(part);
      if (it == node->end()) {
        std::vector<std::string> keys;
        for (const auto& [k, v] : node->items()) keys.push_back(k);
        throw SceneError(prefix + here + " does not exist (keys of " + parent + ": " +
                         (keys.empty() ? "none" : join(keys)) + ")");
      }
      node = &*it;
    } else if (node->is_array()) {
      const bool digits = std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
      if (!digits || part.size() > 9)
        throw SceneError(prefix + parent + " is an array; expected an element index, found \"" + part + "\"");
      const std::size_t index = std::stoul(part);
      if (index >= node->size())
        throw SceneError(prefix + here + " does not exist (" + parent + " has " +
                         std::to_string(node->size()) + (node->size() == 1 ? " element)" : " elements)"));
      if (last) {
        (*node)[index] = std::move(value);
        return;
      }
      node = &(*node)[index];
    } else {
      throw SceneError(prefix + parent + " is " + found(*node) + ", not an object or an array");
    }
    walked = here;
  }
}

// "devices": [{"name": "left", "device": {...}, "stabilizer": {...}, "operator": {...}, "seed": 2}, ...]:
// stabilizer, operator and seed default to the scene's (the seed plus the index).
std::vector<SceneDevice> scene_devices(const json& document, const Scene& scene, const Where& top) {
  const json& list = document.at("devices");
  const Where where = top / "devices";
  if (!list.is_array() || list.empty())
    fail(where, "expected a non-empty array of devices such as [{\"name\": \"left\", \"device\": "
                "{\"plugin\": \"simulated\"}}], found " + found(list));
  std::vector<SceneDevice> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& entry = list[i];
    const Where at = where / i;
    if (!entry.is_object())
      fail(at, "expected an object such as {\"name\": \"left\", \"device\": {\"plugin\": "
               "\"simulated\"}}, found " + found(entry));
    check_keys(entry, {"name", "device", "stabilizer", "operator", "seed"}, at, "a device of the scene");
    SceneDevice d;
    const json* name = find(entry, "name");
    if (!name) fail(at / "name", "required key is missing (a name for the device, e.g. \"left\")");
    d.name = string_value(*name, at / "name", "a string");
    const bool word = !d.name.empty() && std::all_of(d.name.begin(), d.name.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    if (!word)
      fail(at / "name", "expected a name of letters, digits, '_' or '-' (it prefixes the device's log "
                        "columns), found " + found(*name));
    for (const auto& other : out)
      if (other.name == d.name) fail(at / "name", "duplicate device name \"" + d.name + "\"");
    d.device = plugin_section_at(find(entry, "device"), at / "device", "device", "{\"plugin\": \"simulated\"}");
    d.stabilizer = scene.stabilizer;
    if (const json* v = find(entry, "stabilizer"); v || scene.stabilizer.plugin.empty())
      d.stabilizer = plugin_section_at(v, at / "stabilizer", "stabilizer",
                                       "{\"plugin\": \"none\"}, or one for the whole scene");
    d.operator_spec = scene.operator_spec;
    if (const json* v = find(entry, "operator")) {
      if (!v->is_object() && !v->is_null())
        fail(at / "operator", "expected an object such as {\"type\": \"hand\"}, found " + found(*v));
      d.operator_spec = *v;
    }
    d.seed = scene.seed + i;
    if (const json* v = find(entry, "seed")) {
      if (v->is_number_unsigned() || (v->is_number_integer() && v->get<std::int64_t>() >= 0))
        d.seed = v->get<std::uint64_t>();
      else
        fail(at / "seed", "expected an integer >= 0, found " + found(*v));
    }
    out.push_back(std::move(d));
  }
  return out;
}

Scene parse_scene(json document, const fs::path& file, std::span<const std::string> overrides) {
  const std::string name = file.string();
  const Where top{name, ""};
  if (!document.is_object())
    throw SceneError(name + ": expected a JSON object (a scene), found " + found(document));
  Scene scene;
  scene.file = fs::absolute(file).lexically_normal();
  const fs::path dir = scene.directory();

  // A changed profile must be known before the merge; every other override
  // applies to the merged document so that it beats the profile.
  for (const auto& o : overrides)
    if (is_profile_override(o)) apply_override(document, o, name);
  merge_profile(document, name, dir);
  for (const auto& o : overrides)
    if (!is_profile_override(o)) apply_override(document, o, name);
  if (!document.is_object())
    throw SceneError(name + ": expected a JSON object (a scene), found " + found(document));

  check_keys(document,
             {"name", "description", "duration", "seed", "plugin_paths", "device", "devices",
              "collision", "stabilizer", "objects", "operator"},
             top, "a scene (top level)");

  scene.name = file.stem().string();
  if (const json* v = find(document, "name")) scene.name = string_value(*v, top / "name", "a string");
  if (const json* v = find(document, "description"))
    scene.description = string_value(*v, top / "description", "a string");
  if (const json* v = find(document, "duration"))
    scene.duration_s = quantity(*v, "s", top / "duration", Bound::positive);
  if (const json* v = find(document, "seed")) {
    // Parsed JSON gives unsigned numbers; a document built in C++ may hold signed ones.
    if (v->is_number_unsigned() || (v->is_number_integer() && v->get<std::int64_t>() >= 0))
      scene.seed = v->get<std::uint64_t>();
    else
      fail(top / "seed", "expected an integer >= 0, found " + found(*v));
  }
  if (const json* v = find(document, "plugin_paths")) {
    if (!v->is_array())
      fail(top / "plugin_paths", "expected an array of directories, found " + found(*v));
    for (std::size_t i = 0; i < v->size(); ++i) {
      const fs::path p = string_value((*v)[i], top / "plugin_paths" / i, "a directory (a string)");
      scene.plugin_paths.push_back((p.is_absolute() ? p : dir / p).lexically_normal());
    }
  }

  const bool several = document.contains("devices");
  if (several && document.contains("device"))
    fail(top / "devices", "a scene has either one \"device\" or a list of \"devices\", not both");
  if (!several) scene.device = plugin_section(document, "device", name, "{\"plugin\": \"simulated\"}");
  scene.collision = plugin_section(document, "collision", name, "{\"plugin\": \"bullet\"}");
  // With several devices, each may bring its own stabilizer instead.
  if (!several || document.contains("stabilizer"))
    scene.stabilizer = plugin_section(document, "stabilizer", name, "{\"plugin\": \"none\"}");

  if (const json* v = find(document, "objects")) {
    if (!v->is_array()) fail(top / "objects", "expected an array of objects, found " + found(*v));
    for (std::size_t i = 0; i < v->size(); ++i) {
      SceneObject object = scene_object((*v)[i], i, top / "objects" / i, dir);
      for (std::size_t j = 0; j < scene.objects.size(); ++j)
        if (scene.objects[j].name == object.name)
          fail(top / "objects" / i / "name",
               "duplicate object name \"" + object.name + "\" (also objects." + std::to_string(j) + ")");
      scene.objects.push_back(std::move(object));
    }
  }

  if (const json* v = find(document, "operator"); v && !v->is_null()) {
    if (!v->is_object())
      fail(top / "operator", "expected an object such as {\"type\": \"hand\"}, found " + found(*v));
    scene.operator_spec = *v;
  }
  if (several) {
    scene.devices = scene_devices(document, scene, top);
    const SceneDevice& first = scene.devices.front();
    scene.device = first.device;
    scene.stabilizer = first.stabilizer;
    scene.operator_spec = first.operator_spec;
    scene.seed = first.seed;
  }
  scene.resolved = std::move(document);
  return scene;
}

Scene Scene::for_device(std::size_t index) const {
  if (devices.empty() && index == 0) return *this;
  if (index >= devices.size())
    throw SceneError(file.string() + ": devices: no device " + std::to_string(index) + " (the scene has " +
                     std::to_string(device_count()) + ")");
  Scene one = *this;
  const SceneDevice& d = devices[index];
  one.device = d.device;
  one.stabilizer = d.stabilizer;
  one.operator_spec = d.operator_spec;
  one.seed = d.seed;
  one.devices.clear();
  return one;
}

Scene load_scene(const fs::path& file, std::span<const std::string> overrides) {
  return parse_scene(read_json(file, file.string(), "scene file"), file, overrides);
}

const char* shape_name(ShapeType shape) {
  for (const ShapeInfo& s : shapes())
    if (s.type == shape) return s.name;
  return "unknown";
}

}  // namespace haptic
