#include "haptic/config.hpp"

#include <cmath>
#include <sstream>

#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic {
namespace {

// Keys any section may carry for people, never read by plugins.
bool is_documentation_key(const std::string& key) {
  return key == "description" || key == "comment" || key == "source" || key == "sources" ||
         key == "notes" || key.starts_with("_");
}

nlohmann::json default_json(const ConfigKey& key) {
  const std::string text = key.default_value ? key.default_value : "";
  if (key.type == ConfigType::string || key.type == ConfigType::quantity) {
    // Quantities: a JSON number or a unit string. Strings: JSON text
    // ("\"unnamed device\"") or the bare word ("literal").
    try {
      nlohmann::json parsed = nlohmann::json::parse(text);
      if (key.type == ConfigType::quantity || parsed.is_string()) return parsed;
    } catch (const nlohmann::json::exception&) {
    }
    return text;
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    return text;
  }
}

std::string type_name(const nlohmann::json& v) {
  if (v.is_string()) return "the string " + v.dump();
  return std::string(v.type_name()) + " " + v.dump();
}

std::string format_si(double v, const char* unit) {
  std::ostringstream s;
  s << v;
  if (unit && *unit) s << ' ' << unit;
  return s.str();
}

void check_range(double v, const ConfigKey& key, const std::string& where) {
  if (std::isnan(v) || v < key.min || v > key.max) {
    std::string range;
    if (key.min > -1e300 && key.max < 1e300)
      range = "between " + format_si(key.min, key.unit) + " and " + format_si(key.max, key.unit);
    else if (key.min > -1e300)
      range = "at least " + format_si(key.min, key.unit);
    else
      range = "at most " + format_si(key.max, key.unit);
    throw SceneError(where + ": out of range: must be " + range + ", found " +
                     format_si(v, key.unit));
  }
}

nlohmann::json convert(const nlohmann::json& value, const ConfigKey& key, const std::string& where) {
  switch (key.type) {
    case ConfigType::quantity: {
      double v = 0;
      try {
        v = to_si(value, key.unit, where);
      } catch (const UnitError& e) {
        throw SceneError(e.what());
      }
      check_range(v, key, where);
      return v;
    }
    case ConfigType::vector3: {
      if (!value.is_array() || value.size() != 3)
        throw SceneError(where + ": expected an array of 3 values in " + key.unit + ", found " +
                         type_name(value));
      nlohmann::json out = nlohmann::json::array();
      for (std::size_t i = 0; i < 3; ++i) {
        try {
          out.push_back(to_si(value[i], key.unit, where + "." + std::to_string(i)));
        } catch (const UnitError& e) {
          throw SceneError(e.what());
        }
      }
      return out;
    }
    case ConfigType::integer: {
      if (!value.is_number_integer())
        throw SceneError(where + ": expected an integer, found " + type_name(value));
      check_range(static_cast<double>(value.get<long long>()), key, where);
      return value;
    }
    case ConfigType::boolean:
      if (!value.is_boolean())
        throw SceneError(where + ": expected true or false, found " + type_name(value));
      return value;
    case ConfigType::string: {
      if (!value.is_string())
        throw SceneError(where + ": expected a string, found " + type_name(value));
      const std::string choices = key.choices ? key.choices : "";
      if (!choices.empty()) {
        const std::string v = value.get<std::string>();
        std::istringstream in(choices);
        std::string choice;
        bool ok = false;
        while (std::getline(in, choice, '|')) ok = ok || choice == v;
        if (!ok) {
          std::string list = choices;
          for (auto& c : list)
            if (c == '|') c = ',';
          throw SceneError(where + ": expected one of " + list + ", found \"" + v + "\"");
        }
      }
      return value;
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

Config validate_config(const nlohmann::json& section, const ConfigKey* keys, std::size_t key_count,
                       const std::string& where, const std::string& plugin_name) {
  if (!section.is_object())
    throw SceneError(where + ": expected an object, found " + type_name(section));
  for (const auto& [name, value] : section.items()) {
    if (is_documentation_key(name)) continue;
    bool known = false;
    for (std::size_t i = 0; i < key_count; ++i) known = known || name == keys[i].name;
    if (!known) {
      std::string list;
      for (std::size_t i = 0; i < key_count; ++i) list += (i ? ", " : "") + std::string(keys[i].name);
      throw SceneError(where + "." + name + ": unknown key for plugin \"" + plugin_name +
                       "\" (known keys: " + (list.empty() ? "none" : list) + ")");
    }
  }
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < key_count; ++i) {
    const ConfigKey& key = keys[i];
    const std::string key_where = where + "." + key.name;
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

}  // namespace haptic
