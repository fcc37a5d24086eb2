#include "haptic/config.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "haptic/errors.hpp"
#include "haptic/units.hpp"
#include "hints.hpp"

namespace haptic {
namespace {

using schema::found;
using schema::with_article;

nlohmann::json default_json(const ConfigKey& key) {
  // Without exceptions: a bare word is no JSON text, and a run that builds
  // its engine afresh reads every default of every plugin.
  const std::string text = key.default_value ? key.default_value : "";
  const nlohmann::json parsed = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded()) return text;
  // Quantities: a JSON number or a unit string. Strings: JSON text
  // ("\"unnamed device\"") or the bare word ("literal").
  if (key.type == ConfigType::string && !parsed.is_string()) return text;
  return parsed;
}

std::string format_si(double v, const char* unit) {
  std::ostringstream s;
  s << v;
  if (v != 0.0 && unit && *unit && std::string_view(unit) != "1") s << ' ' << unit;
  return s.str();
}

// " > 0", " >= 1 Hz", " between 1 Hz and 100000 Hz", "" (no bound).
std::string bound_text(const ConfigKey& key) {
  const bool has_min = key.min > -1e300, has_max = key.max < 1e300;
  const std::string lo = format_si(key.min, key.unit), hi = format_si(key.max, key.unit);
  if (has_min && has_max)
    return key.min_exclusive ? " above " + lo + " and at most " + hi : " between " + lo + " and " + hi;
  if (has_min) return (key.min_exclusive ? " > " : " >= ") + lo;
  if (has_max) return " <= " + hi;
  return "";
}

bool in_range(double v, const ConfigKey& key) {
  if (std::isnan(v)) return false;
  if (std::isinf(v) && key.max != std::numeric_limits<double>::infinity()) return false;
  return (key.min_exclusive ? v > key.min : v >= key.min) && v <= key.max;
}

// "FILE: a.b" + "c" -> "FILE: a.b.c"; a bare "FILE" (a document's top level) -> "FILE: c".
std::string key_path(const std::string& where, const std::string& key) {
  return where.find(": ") == std::string::npos ? where + ": " + key : where + "." + key;
}

std::string kind_of(const ConfigKey& key) { return describe_dimension(parse_dimension(key.unit)); }

double quantity(const nlohmann::json& value, const ConfigKey& key, const std::string& where) {
  double v = 0.0;
  try {
    v = to_si(value, key.unit, where);
  } catch (const UnitError& e) {
    throw SceneError(e.what());
  }
  if (!in_range(v, key)) {
    const bool finite_wanted = std::isinf(v) && key.max != std::numeric_limits<double>::infinity();
    throw SceneError(where + ": expected " + with_article((finite_wanted ? "finite " : "") + kind_of(key)) +
                     bound_text(key) + ", found " + found(value));
  }
  return v;
}

// The plural of a kind for "an array of 3 lengths (m)".
std::string plural(const std::string& kind) {
  const auto space = kind.find(" (");
  return space == std::string::npos ? "numbers" : kind.substr(0, space) + "s" + kind.substr(space);
}

std::vector<std::string> choices_of(const ConfigKey& key) {
  std::vector<std::string> out;
  std::istringstream in(key.choices ? key.choices : "");
  for (std::string choice; std::getline(in, choice, '|');) out.push_back(choice);
  return out;
}

nlohmann::json convert(const nlohmann::json& value, const ConfigKey& key, const std::string& where) {
  switch (key.type) {
    case ConfigType::quantity:
      return quantity(value, key, where);
    case ConfigType::vector3: {
      if (!value.is_array() || value.size() != 3)
        throw SceneError(where + ": expected an array of 3 " + plural(kind_of(key)) + ", found " + found(value));
      nlohmann::json out = nlohmann::json::array();
      for (std::size_t i = 0; i < 3; ++i) out.push_back(quantity(value[i], key, where + "." + std::to_string(i)));
      return out;
    }
    case ConfigType::integer: {
      // Parsed JSON gives unsigned numbers; a document built in C++ may hold signed ones.
      const bool integral = value.is_number_integer();
      const double v = value.is_number_unsigned() ? static_cast<double>(value.get<std::uint64_t>())
                       : integral                 ? static_cast<double>(value.get<std::int64_t>())
                                                  : 0.0;
      if (!integral || !in_range(v, key))
        throw SceneError(where + ": expected an integer" + bound_text(key) + ", found " + found(value));
      return value;
    }
    case ConfigType::boolean:
      if (!value.is_boolean()) throw SceneError(where + ": expected true or false, found " + found(value));
      return value;
    case ConfigType::string: {
      const auto choices = choices_of(key);
      if (!value.is_string())
        throw SceneError(where + ": expected " +
                         (choices.empty() ? std::string("a string") : "one of " + schema::join(choices)) +
                         ", found " + found(value));
      if (choices.empty()) return value;
      const std::string v = value.get<std::string>();
      for (const auto& c : choices)
        if (c == v) return value;
      throw SceneError(where + ": expected one of " + schema::join(choices) + ", found " + found(value) +
                       schema::did_you_mean(v, choices));
    }
    case ConfigType::json:
      return value;
  }
  return value;
}

}  // namespace

Config::Config(nlohmann::json values, std::string where)
    : values_(std::move(values)), where_(std::move(where)) {}

const nlohmann::json& Config::at(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end() || it->is_null())
    throw Error(where_ + "." + key + ": no value (the plugin asked for a key it did not declare, "
                "or one that is \"auto\")");
  return *it;
}

bool Config::has(const std::string& key) const {
  const auto it = values_.find(key);
  return it != values_.end() && !it->is_null();
}
double Config::number(const std::string& key) const { return at(key).get<double>(); }
double Config::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}
long long Config::integer(const std::string& key) const { return at(key).get<long long>(); }
bool Config::boolean(const std::string& key) const { return at(key).get<bool>(); }
std::string Config::string(const std::string& key) const { return at(key).get<std::string>(); }
Eigen::Vector3d Config::vector(const std::string& key) const {
  const auto& v = at(key);
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}
const nlohmann::json& Config::raw(const std::string& key) const { return at(key); }
const nlohmann::json& Config::raw_or_null(const std::string& key) const {
  static const nlohmann::json null;
  const auto it = values_.find(key);
  return it == values_.end() ? null : *it;
}

Config validate_config(const nlohmann::json& section, const ConfigKey* keys, std::size_t key_count,
                       const std::string& where, const std::string& what) {
  if (!section.is_object()) throw SceneError(where + ": expected an object, found " + found(section));
  std::vector<std::string> names;
  for (std::size_t i = 0; i < key_count; ++i) names.emplace_back(keys[i].name);
  for (const auto& [name, value] : section.items()) {
    if (schema::is_documentation_key(name)) continue;
    bool known = false;
    for (const auto& n : names) known = known || name == n;
    if (!known)
      throw SceneError(key_path(where, name) + ": unknown key for " + what + schema::did_you_mean(name, names) +
                       " (known keys: " + (names.empty() ? "none" : schema::join(names)) + ")");
  }
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < key_count; ++i) {
    const ConfigKey& key = keys[i];
    const std::string key_where = key_path(where, key.name);
    const auto it = section.find(key.name);
    nlohmann::json value;
    if (it != section.end()) {
      value = *it;
    } else {
      if (!key.default_value || !*key.default_value)
        throw SceneError(key_where + ": required key is missing (" + key.description + ")");
      value = default_json(key);
    }
    if (value.is_string() && value.get<std::string>() == "auto") {
      const bool has_auto = key.default_value && std::string(key.default_value) == "auto";
      if (has_auto) {
        out[key.name] = nullptr;
        continue;
      }
      // A string key may list "auto" among its choices; any other key has no
      // derived value, and a plugin asking for it later would fail obscurely.
      if (key.type != ConfigType::string)
        throw SceneError(key_where + ": \"auto\" is not allowed for this key (it has no derived "
                         "value; " + key.description + ")");
    }
    out[key.name] = convert(value, key, key_where);
  }
  return Config(std::move(out), where);
}

std::optional<ConfigKey> find_key(std::span<const ConfigKey> keys, std::string_view path) {
  const std::size_t dot = path.find('.');
  const std::string_view name = path.substr(0, dot);
  const std::string_view index = dot == std::string_view::npos ? std::string_view() : path.substr(dot + 1);
  const bool element = !index.empty() && index.find_first_not_of("0123456789") == std::string_view::npos;
  if (dot != std::string_view::npos && !element) return std::nullopt;
  for (const ConfigKey& key : keys) {
    if (name != key.name) continue;
    if (!element) return key;
    if (key.type != ConfigType::vector3) return std::nullopt;
    ConfigKey one = key;
    one.type = ConfigType::quantity;
    return one;
  }
  return std::nullopt;
}

}  // namespace haptic
