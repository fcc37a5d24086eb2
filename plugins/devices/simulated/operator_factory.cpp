#include "operator_factory.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <optional>
#include <array>
#include <span>
#include <sstream>
#include <string_view>
#include <vector>

#include "constant_push.hpp"
#include "hand_operator.hpp"
#include "haptic/config.hpp"
#include "haptic/hints.hpp"
#include "haptic/errors.hpp"
#include "haptic/units.hpp"
#include "prescribed_motion.hpp"

namespace haptic::plugins::simulated {
namespace {

using haptic::Config;
using haptic::ConfigKey;
using haptic::ConfigType;
using haptic::SceneError;

constexpr double kInf = 1e300;
constexpr double kDefaultReleaseDistance_m = 0.010;

// The keys of each operator type and script segment ("type" is checked first).
constexpr std::array kConstantPushKeys{
    ConfigKey{"force", ConfigType::vector3, "N", "", "force on the handle, world frame"},
};
constexpr std::array kPrescribedKeys{
    ConfigKey{"center", ConfigType::vector3, "m", "auto", "mean position (auto = initial_position)"},
    ConfigKey{"amplitude", ConfigType::vector3, "m", "", "sinusoid amplitude per axis"},
    ConfigKey{"frequency", ConfigType::quantity, "Hz", "", "sinusoid frequency", 0.0, 1e5},
    ConfigKey{"phase", ConfigType::quantity, "rad", "0 rad", "phase at t = 0"},
};
constexpr std::array kHandKeys{
    ConfigKey{"coupling", ConfigType::string, "", "\"grip\"",
              "grip: hand body through a grip spring-damper; rigid: hand mass on the handle", -kInf,
              kInf, "grip|rigid"},
    ConfigKey{"mass", ConfigType::quantity, "kg", "0.3 kg", "hand (and arm) mass; literature 0.1-1 kg",
              1e-4, 100.0},
    ConfigKey{"damping", ConfigType::quantity, "N*s/m", "2 N*s/m",
              "damping toward the reference; literature 1-10 N*s/m", 0.0, 1e4},
    ConfigKey{"stiffness", ConfigType::quantity, "N/m", "300 N/m",
              "stiffness toward the reference; literature 100-1000 N/m", 0.0, 1e6},
    ConfigKey{"grip_stiffness", ConfigType::quantity, "N/m", "300 N/m",
              "grip spring between hand and handle (light grasp)", 0.0, 1e6},
    ConfigKey{"grip_damping", ConfigType::quantity, "N*s/m", "0.3 N*s/m",
              "grip damping between hand and handle (light grasp)", 0.0, 1e4},
    ConfigKey{"start", ConfigType::vector3, "m", "auto",
              "reference start point (auto = initial_position)"},
    ConfigKey{"tremor_amplitude", ConfigType::quantity, "N", "0 N", "sinusoidal tremor force per axis",
              0.0, 100.0},
    ConfigKey{"tremor_frequency", ConfigType::quantity, "Hz", "10 Hz",
              "tremor frequency; physiological tremor 8-12 Hz", 0.0, 1000.0},
    ConfigKey{"noise", ConfigType::quantity, "N", "0 N", "rms of band-limited force noise per axis",
              0.0, 100.0},
    ConfigKey{"noise_bandwidth", ConfigType::quantity, "Hz", "20 Hz", "first-order cutoff of the noise",
              1e-3, 1e4},
    ConfigKey{"script", ConfigType::json, "", "[]", "segments of the reference (docs/operators.md)"},
};

constexpr std::array kMoveKeys{
    ConfigKey{"direction", ConfigType::vector3, "1", "auto", "unit direction (with distance)"},
    ConfigKey{"distance", ConfigType::quantity, "m", "auto", "how far along direction", 0.0, 10.0},
    ConfigKey{"to", ConfigType::vector3, "m", "auto", "absolute end point"},
    ConfigKey{"by", ConfigType::vector3, "m", "auto", "relative displacement"},
    ConfigKey{"speed", ConfigType::quantity, "m/s", "20 mm/s", "reference speed", 1e-6, 100.0},
};
constexpr std::array kPressKeys{
    ConfigKey{"direction", ConfigType::vector3, "1", "[0, -1, 0]", "unit press direction"},
    ConfigKey{"depth", ConfigType::quantity, "m", "auto", "press the reference this far", 0.0, 10.0},
    ConfigKey{"force", ConfigType::quantity, "N", "auto", "press until the hand feels this force",
              0.0, 1000.0},
    ConfigKey{"max_depth", ConfigType::quantity, "m", "50 mm",
              "a press to a force stops here at the latest", 0.0, 10.0},
    ConfigKey{"speed", ConfigType::quantity, "m/s", "5 mm/s", "reference speed", 1e-6, 100.0},
};
constexpr std::array kHoldKeys{
    ConfigKey{"duration", ConfigType::quantity, "s", "", "time to hold still", 0.0, 1e6},
};
constexpr std::array kCyclesKeys{
    ConfigKey{"direction", ConfigType::vector3, "1", "[0, -1, 0]", "unit press direction"},
    ConfigKey{"amplitude", ConfigType::quantity, "m", "", "half of the peak-to-peak travel", 0.0, 10.0},
    ConfigKey{"frequency", ConfigType::quantity, "Hz", "", "cycles per second", 1e-6, 1000.0},
    ConfigKey{"count", ConfigType::integer, "", "auto", "number of cycles (default 1)", 0, 1e9},
    ConfigKey{"duration", ConfigType::quantity, "s", "auto", "instead of count", 0.0, 1e6},
};
constexpr std::array kForceCyclesKeys{
    ConfigKey{"direction", ConfigType::vector3, "1", "[0, -1, 0]", "unit press direction"},
    ConfigKey{"high", ConfigType::quantity, "N", "", "press until the hand feels this force", 0.0, 1000.0},
    ConfigKey{"low", ConfigType::quantity, "N", "", "then ease off until it feels this one", 0.0, 1000.0},
    ConfigKey{"speed", ConfigType::quantity, "m/s", "5 mm/s", "reference speed both ways", 1e-6, 100.0},
    ConfigKey{"count", ConfigType::integer, "", "1", "press/ease-off cycles", 0, 1e9},
    ConfigKey{"max_depth", ConfigType::quantity, "m", "50 mm",
              "the reference stays this close to the segment's start; reaching it ends the segment", 1e-6,
              10.0},
};
constexpr std::array kTapKeys{
    ConfigKey{"direction", ConfigType::vector3, "1", "[0, -1, 0]", "unit tap direction"},
    ConfigKey{"depth", ConfigType::quantity, "m", "", "how far the reference goes in", 0.0, 10.0},
    ConfigKey{"duration", ConfigType::quantity, "s", "100 ms", "in and out", 1e-6, 1e6},
};
constexpr std::array kDragKeys{
    ConfigKey{"path", ConfigType::json, "", "", "points, offsets from the segment start"},
    ConfigKey{"speed", ConfigType::quantity, "m/s", "20 mm/s", "speed along the path", 1e-6, 100.0},
};

// Checks keys (besides "type") and converts to SI.
Config check(const nlohmann::json& section, std::span<const ConfigKey> keys, const std::string& where,
             const std::string& what) {
  nlohmann::json rest = section;
  rest.erase("type");
  return haptic::validate_config(rest, keys.data(), keys.size(), where, what);
}

std::string type_of(const nlohmann::json& section, const std::string& where, const char* choices) {
  if (!section.is_object())
    throw SceneError(where + ": expected an object, found " + std::string(section.type_name()) + " " +
                     section.dump());
  const auto it = section.find("type");
  if (it == section.end() || !it->is_string())
    throw SceneError(where + ".type: required key is missing or not a string (one of " + choices + ")");
  return it->get<std::string>();
}

// "a, b, c" -> {"a", "b", "c"}: the names a "did you mean" chooses from.
std::vector<std::string> names_in(std::string_view list) {
  std::vector<std::string> out;
  for (std::size_t at = 0; at <= list.size();) {
    const std::size_t comma = std::min(list.find(", ", at), list.size());
    out.emplace_back(list.substr(at, comma - at));
    at = comma + 2;
  }
  return out;
}

// A person's reading of a segment's numbers (its plan in `haptic validate`).
std::string shown(double si, const char* unit) { return haptic::readable_quantity(si, unit); }
std::string shown(const Eigen::Vector3d& v, const char* unit) {
  const haptic::DisplayUnit u = haptic::display_unit(unit);
  std::ostringstream out;
  out << '[' << v.x() * u.per_si << ", " << v.y() * u.per_si << ", " << v.z() * u.per_si << ']';
  if (!u.symbol.empty()) out << ' ' << u.symbol;
  return out.str();
}

Eigen::Vector3d unit(const Config& c, const std::string& key, const std::string& where) {
  const Eigen::Vector3d d = c.vector(key);
  const double n = d.norm();
  if (!(n > 0.0)) throw SceneError(where + "." + key + ": a direction must not be zero");
  return d / n;
}

ScriptSegment parse_segment(const nlohmann::json& j, const std::string& where,
                            std::vector<Eigen::Vector3d>& path) {
  constexpr const char* kTypes = "approach, move, press, hold, cycles, force_cycles, tap, release, drag";
  const std::string type = type_of(j, where, kTypes);
  ScriptSegment s;
  using K = ScriptSegment::Kind;
  if (type == "approach" || type == "release" || type == "move") {
    const Config c = check(j, kMoveKeys, where, "a " + type + " segment");
    s.kind = K::move;
    s.speed_m_per_s = c.number("speed");
    const int given = int(c.has("to")) + int(c.has("by")) + int(c.has("distance"));
    // A release without a target goes 10 mm back along its direction (docs/operators.md).
    const bool default_release = type == "release" && given == 0;
    if (given != 1 && !default_release)
      throw SceneError(where + ": give exactly one of to, by, distance (found " + std::to_string(given) +
                       ")");
    const std::string speed = " at " + shown(s.speed_m_per_s, "m/s");
    if (c.has("to")) {
      s.absolute = true;
      s.target = c.vector("to");
      s.summary = type + " to " + shown(s.target, "m") + speed;
    } else if (c.has("by")) {
      s.offset = c.vector("by");
      s.summary = type + " by " + shown(s.offset, "m") + speed;
    } else {
      Eigen::Vector3d dir(0.0, type == "release" ? 1.0 : -1.0, 0.0);
      if (c.has("direction")) dir = unit(c, "direction", where);
      s.direction = dir;
      const double distance = default_release ? kDefaultReleaseDistance_m : c.number("distance");
      s.offset = dir * distance;
      s.summary = type + " " + shown(distance, "m") + " along " + shown(dir, "1") + speed +
                  (default_release ? " (the default distance)" : "");
    }
  } else if (type == "press") {
    const Config c = check(j, kPressKeys, where, "a press segment");
    s.direction = unit(c, "direction", where);
    s.speed_m_per_s = c.number("speed");
    if (c.has("depth") == c.has("force"))
      throw SceneError(where + ": give exactly one of depth, force");
    const std::string how = " along " + shown(s.direction, "1") + " at " + shown(s.speed_m_per_s, "m/s");
    if (c.has("depth")) {
      s.kind = K::press_depth;
      s.depth_m = c.number("depth");
      s.summary = "press " + shown(s.depth_m, "m") + how;
    } else {
      s.kind = K::press_force;
      s.force_N = c.number("force");
      s.depth_m = c.number("max_depth");
      s.summary = "press to " + shown(s.force_N, "N") + how + ", ends when felt (at most " +
                  shown(s.depth_m, "m") + ", " + shown(s.depth_m / s.speed_m_per_s, "s") + ")";
    }
  } else if (type == "hold") {
    const Config c = check(j, kHoldKeys, where, "a hold segment");
    s.kind = K::hold;
    s.duration_s = c.number("duration");
    s.summary = "hold still";
  } else if (type == "cycles") {
    const Config c = check(j, kCyclesKeys, where, "a cycles segment");
    s.kind = K::cycles;
    s.direction = unit(c, "direction", where);
    s.amplitude_m = c.number("amplitude");
    s.frequency_Hz = c.number("frequency");
    if (c.has("count") && c.has("duration")) throw SceneError(where + ": give count or duration, not both");
    s.duration_s = c.has("duration") ? c.number("duration")
                                     : static_cast<double>(c.has("count") ? c.integer("count") : 1) /
                                           s.frequency_Hz;
    s.summary = "cycles of " + shown(s.amplitude_m, "m") + " at " + shown(s.frequency_Hz, "Hz") + " along " +
                shown(s.direction, "1") + " (" + shown(s.duration_s * s.frequency_Hz, "1") + " cycles)";
  } else if (type == "force_cycles") {
    const Config c = check(j, kForceCyclesKeys, where, "a force_cycles segment");
    s.kind = K::force_cycles;
    s.direction = unit(c, "direction", where);
    s.force_N = c.number("high");
    s.low_force_N = c.number("low");
    if (!(s.low_force_N < s.force_N))
      throw SceneError(where + ".low: must be below high (" + std::to_string(s.force_N) + " N), got " +
                       std::to_string(s.low_force_N) + " N");
    s.speed_m_per_s = c.number("speed");
    s.count = c.integer("count");
    s.depth_m = c.number("max_depth");
    s.summary = std::to_string(s.count) + " force cycles between " + shown(s.low_force_N, "N") + " and " +
                shown(s.force_N, "N") + " at " + shown(s.speed_m_per_s, "m/s") + ", ends when felt";
  } else if (type == "tap") {
    const Config c = check(j, kTapKeys, where, "a tap segment");
    s.kind = K::tap;
    s.direction = unit(c, "direction", where);
    s.depth_m = c.number("depth");
    s.duration_s = c.number("duration");
    s.summary = "tap " + shown(s.depth_m, "m") + " along " + shown(s.direction, "1");
  } else if (type == "drag") {
    const Config c = check(j, kDragKeys, where, "a drag segment");
    s.kind = K::drag;
    s.speed_m_per_s = c.number("speed");
    const nlohmann::json& points = c.raw("path");
    if (!points.is_array() || points.empty())
      throw SceneError(where + ".path: expected a non-empty array of points [x, y, z] in m");
    s.path_begin = path.size();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::string pw = where + ".path." + std::to_string(i);
      const auto& p = points[i];
      if (!p.is_array() || p.size() != 3)
        throw SceneError(pw + ": expected an array of 3 lengths, found " + p.dump());
      Eigen::Vector3d v;
      for (int k = 0; k < 3; ++k) {
        try {
          v[k] = haptic::to_si(p[k], "m", pw + "." + std::to_string(k));
        } catch (const haptic::UnitError& e) {
          throw SceneError(e.what());
        }
      }
      path.push_back(v);
    }
    s.path_end = path.size();
    double length = 0.0;
    for (std::size_t i = s.path_begin; i < s.path_end; ++i)
      length += (path[i] - (i > s.path_begin ? path[i - 1] : Eigen::Vector3d::Zero())).norm();
    s.summary = "drag through " + std::to_string(s.path_end - s.path_begin) + " point(s), " + shown(length, "m") +
                " at " + shown(s.speed_m_per_s, "m/s");
  } else {
    throw SceneError(where + ".type: unknown segment type \"" + type + "\"" + haptic::did_you_mean(type, names_in(kTypes)) +
                     " (known: " + kTypes + ")");
  }
  return s;
}

std::unique_ptr<OperatorModel> make_hand(const nlohmann::json& spec, const std::string& where,
                                         const Eigen::Vector3d& handle_start, std::uint64_t seed) {
  const Config c = check(spec, kHandKeys, where, "a hand operator");
  HandParams p;
  p.rigid = c.string("coupling") == "rigid";
  p.mass_kg = c.number("mass");
  p.damping_N_s_per_m = c.number("damping");
  p.stiffness_N_per_m = c.number("stiffness");
  p.grip_stiffness_N_per_m = c.number("grip_stiffness");
  p.grip_damping_N_s_per_m = c.number("grip_damping");
  p.start_m = c.has("start") ? c.vector("start") : handle_start;
  p.tremor_amplitude_N = c.number("tremor_amplitude");
  p.tremor_frequency_Hz = c.number("tremor_frequency");
  p.noise_N = c.number("noise");
  p.noise_bandwidth_Hz = c.number("noise_bandwidth");

  const nlohmann::json& script = c.raw("script");
  if (!script.is_array()) throw SceneError(where + ".script: expected an array of segments");
  std::vector<ScriptSegment> segments;
  std::vector<Eigen::Vector3d> path;
  for (std::size_t i = 0; i < script.size(); ++i)
    segments.push_back(parse_segment(script[i], where + ".script." + std::to_string(i), path));
  return std::make_unique<HandOperator>(p, HandScript(std::move(segments), std::move(path)),
                                        handle_start, seed);
}

}  // namespace

std::unique_ptr<OperatorModel> make_operator(const nlohmann::json* spec, const std::string& where,
                                             const Eigen::Vector3d& handle_start_m, std::uint64_t seed) {
  if (spec == nullptr || spec->is_null()) return nullptr;
  constexpr const char* kTypes = "none, constant_push, hand, prescribed_motion";
  const std::string type = type_of(*spec, where, kTypes);
  if (type == "none") {
    check(*spec, std::span<const ConfigKey>{}, where, "the none operator");
    return nullptr;
  }
  if (type == "constant_push") {
    const Config c = check(*spec, kConstantPushKeys, where, "a constant_push operator");
    return std::make_unique<ConstantPush>(c.vector("force"));
  }
  if (type == "prescribed_motion") {
    const Config c = check(*spec, kPrescribedKeys, where, "a prescribed_motion operator");
    return std::make_unique<PrescribedMotion>(c.has("center") ? c.vector("center") : handle_start_m,
                                              c.vector("amplitude"), c.number("frequency"),
                                              c.number("phase"));
  }
  if (type == "hand") return make_hand(*spec, where, handle_start_m, seed);
  throw SceneError(where + ".type: unknown operator type \"" + type + "\"" + haptic::did_you_mean(type, names_in(kTypes)) +
                   " (known: " + kTypes + ")");
}

std::vector<OperatorSegment> describe_script(const nlohmann::json& spec, const OperatorModel* op) {
  std::vector<OperatorSegment> out;
  if (!spec.is_object() || !spec.contains("script") || !spec["script"].is_array()) return out;
  const auto& script = spec["script"];
  const auto* hand = dynamic_cast<const HandOperator*>(op);
  const std::vector<double> durations =
      hand ? hand->script().planned_durations(hand->params().start_m) : std::vector<double>();
  for (std::size_t k = 0; k < script.size(); ++k) {
    OperatorSegment s;
    s.type = script[k].value("type", "");
    s.holds_contact = s.type == "press" || s.type == "hold" || s.type == "cycles" || s.type == "drag";
    if (s.type == "hold" && k > 0 && script[k - 1].value("type", "") == "press") s.continues = static_cast<int>(k) - 1;
    if (hand && k < durations.size()) {
      s.summary = hand->script().segments()[k].summary;
      s.duration_s = durations[k];
    }
    out.push_back(std::move(s));
  }
  out.push_back({"end", true, -1, "the reference holds still", std::numeric_limits<double>::infinity()});
  return out;
}

std::optional<ConfigKey> operator_key(const nlohmann::json& spec, std::string_view path) {
  if (!spec.is_object() || !spec.contains("type") || !spec["type"].is_string()) return std::nullopt;
  const std::string type = spec["type"].get<std::string>();
  if (type == "constant_push") return haptic::find_key(kConstantPushKeys, path);
  if (type == "prescribed_motion") return haptic::find_key(kPrescribedKeys, path);
  if (type != "hand") return std::nullopt;
  if (!path.starts_with("script.")) return haptic::find_key(kHandKeys, path);
  // "script.N.key": the keys of segment N's type.
  const std::string_view rest = path.substr(7);
  const std::size_t dot = rest.find('.');
  if (dot == std::string_view::npos) return std::nullopt;
  const std::size_t index = std::strtoul(std::string(rest.substr(0, dot)).c_str(), nullptr, 10);
  const auto& script = spec.value("script", nlohmann::json::array());
  if (!script.is_array() || index >= script.size() || !script[index].is_object()) return std::nullopt;
  const std::string segment = script[index].value("type", "");
  const std::string_view key = rest.substr(dot + 1);
  if (segment == "approach" || segment == "release" || segment == "move") return haptic::find_key(kMoveKeys, key);
  if (segment == "press") return haptic::find_key(kPressKeys, key);
  if (segment == "hold") return haptic::find_key(kHoldKeys, key);
  if (segment == "cycles") return haptic::find_key(kCyclesKeys, key);
  if (segment == "force_cycles") return haptic::find_key(kForceCyclesKeys, key);
  if (segment == "tap") return haptic::find_key(kTapKeys, key);
  if (segment == "drag") return haptic::find_key(kDragKeys, key);
  return std::nullopt;
}

}  // namespace haptic::plugins::simulated
