#include "replay_plugin.hpp"

#include <array>
#include <cctype>

#include "haptic/device_profile.hpp"
#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic::plugins::replay {
namespace {

using haptic::ConfigKey;
using haptic::ConfigType;

constexpr std::array kKeys{
    ConfigKey{"file", ConfigType::string, "", "",
              "the log to play: a CSV written by haptic run --record, or any CSV with a header line; "
              "relative to the scene file"},
    ConfigKey{"time_column", ConfigType::string, "", "\"time_s\"", "name of the time column (in time_unit)"},
    ConfigKey{"position_columns", ConfigType::json, "", "[\"x_m\", \"y_m\", \"z_m\"]",
              "names of the x, y, z position columns (in length_unit); \"\" holds that axis at 0"},
    ConfigKey{"velocity_columns", ConfigType::json, "", "auto",
              "names of the x, y, z velocity columns (length_unit per time_unit), [] = backward "
              "difference of the positions; auto = the engine's vx_m_per_s, ... when present, else [] "},
    ConfigKey{"length_unit", ConfigType::string, "", "\"m\"",
              "unit of the position columns: \"m\", \"mm\", \"cm\", \"um\", \"in\" or a length such as \"0.1 mm\""},
    ConfigKey{"time_unit", ConfigType::string, "", "\"s\"",
              "unit of the time column: \"s\", \"ms\", \"us\" or a time such as \"10 ms\""},
    ConfigKey{"offset", ConfigType::vector3, "m", "[0, 0, 0]",
              "added to every replayed position (places the recorded motion in the scene)"},
};

// "mm" or "0.1 mm" -> SI size of one unit, checked against `dimension`.
double unit_size(const haptic::Config& c, const char* key, const haptic::Dimension& dimension, const char* what) {
  const std::string text = c.string(key);
  const std::string where = c.where() + "." + key;
  const bool has_number = !text.empty() && (std::isdigit(static_cast<unsigned char>(text.front())) ||
                                            text.front() == '.' || text.front() == '+');
  haptic::Quantity q;
  try {
    q = haptic::parse_quantity(has_number ? text : "1 " + text);
  } catch (const haptic::UnitError& e) {
    throw haptic::SceneError(where + ": " + e.what());
  }
  if (!(q.dimension == dimension) || !(q.si > 0.0))
    throw haptic::SceneError(where + ": expected a " + what + " unit such as \"" +
                             (dimension.length ? "mm" : "ms") + "\", found \"" + text + "\" (" +
                             haptic::describe_dimension(q.dimension) + ")");
  return q.si;
}

// A JSON array of 3 column names (x, y, z), or [] when `allow_empty`.
std::vector<std::string> names(const haptic::Config& c, const char* key, bool allow_empty) {
  const nlohmann::json& v = c.raw(key);
  const std::string where = c.where() + "." + key;
  const bool ok_size = v.is_array() && (v.size() == 3 || (allow_empty && v.empty()));
  if (!ok_size)
    throw haptic::SceneError(where + ": expected an array of 3 column names (x, y, z; \"\" for none)" +
                             (allow_empty ? std::string(", or []") : "") + ", found " + v.dump());
  std::vector<std::string> out;
  for (const auto& n : v) {
    if (!n.is_string()) throw haptic::SceneError(where + ": expected column names (strings), found " + n.dump());
    out.push_back(n.get<std::string>());
  }
  return out;
}

std::unique_ptr<haptic::Device> create(const haptic::PluginContext& context) {
  return make_replay_device(context);
}

}  // namespace

std::span<const ConfigKey> plugin_keys() { return kKeys; }

std::unique_ptr<ReplayDevice> make_replay_device(const haptic::PluginContext& context) {
  if (context.config == nullptr) throw haptic::DeviceError("replay device: no configuration");
  const haptic::Config& c = *context.config;
  LogColumns columns;
  columns.time = c.string("time_column");
  columns.position = names(c, "position_columns", false);
  columns.velocity_auto = !c.has("velocity_columns");
  if (!columns.velocity_auto) columns.velocity = names(c, "velocity_columns", true);
  columns.length_m = unit_size(c, "length_unit", haptic::Dimension{0, 1, 0}, "length");
  columns.time_s = unit_size(c, "time_unit", haptic::Dimension{0, 0, 1}, "time");
  columns.offset_m = c.vector("offset");

  const std::string file = c.string("file");
  if (file.empty()) throw haptic::SceneError(c.where() + ".file: expected the path of a CSV log, found \"\"");
  std::filesystem::path path(file);
  if (path.is_relative()) path = context.scene_dir / path;
  path = path.lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw haptic::SceneError(c.where() + ".file: cannot find the replay log \"" + file + "\" (looked for " +
                             path.string() + ")");
  ReplayLog log = load_replay_log(path, path.string(), columns);
  return std::make_unique<ReplayDevice>(haptic::device_info_from_config(c), std::move(log));
}

const haptic::PluginDescriptor* descriptor() {
  static const haptic::PluginDescriptor d{
      haptic::kPluginAbiVersion,
      haptic::PluginKind::device,
      "replay",
      "0.1.0",
      "plays a recorded motion (haptic run --record CSV, or time + position CSV) as the device position, "
      "open loop: forces are recorded, move nothing",
      kKeys.data(),
      kKeys.size(),
      &create,
      nullptr,
      nullptr};
  return &d;
}

}  // namespace haptic::plugins::replay

HAPTIC_EXPORT_PLUGIN(haptic::plugins::replay::descriptor)
