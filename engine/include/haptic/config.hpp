#pragma once
// Key tables, and the validated configuration a section becomes. A plugin
// declares its keys; the scene's objects, materials and shapes are declared
// the same way, so every key of a scene gets the same checks (unknown key
// with "did you mean", wrong type, wrong unit, out of range) and the same
// messages, and every quantity is converted to SI before anyone reads it.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <boost/config.hpp>
#include <nlohmann/json.hpp>

namespace haptic {

enum class ConfigType {
  quantity,  // a number in SI or a string with a unit; `unit` says which
  vector3,   // three quantities of `unit`
  integer,
  boolean,
  string,    // free text or one of `choices` ("a|b|c")
  json,      // validated by the plugin itself (operator scripts, point lists)
};

// One key of a plugin's configuration. Plain literals so that descriptors can
// be constant data in the plugin library.
struct ConfigKey {
  const char* name;
  ConfigType type;
  const char* unit;           // SI unit expression for quantity/vector3 ("N/m"), else ""
  const char* default_value;  // JSON text or a quantity ("0.8 N/mm"); "auto" = derived by
                              // the plugin (see description); "" = required
  const char* description;    // one line, with the origin of the default
  double min = -1e300;        // allowed range in SI (quantity, vector3 elements, integer);
  double max = 1e300;         // max = +inf also allows an infinite value
  const char* choices = "";   // for string keys: "literal|every_sample"
  bool min_exclusive = false; // the value must be above min, not at it ("> 0")
};

// The validated configuration of one plugin instance, all quantities in SI.
class BOOST_SYMBOL_VISIBLE Config {
 public:
  Config() = default;
  Config(nlohmann::json values, std::string where);

  // True when the key has a value (given or defaulted, not "auto").
  bool has(const std::string& key) const;
  double number(const std::string& key) const;
  // The number, or `fallback` when the key is "auto" / absent.
  double number_or(const std::string& key, double fallback) const;
  long long integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;
  Eigen::Vector3d vector(const std::string& key) const;
  const nlohmann::json& raw(const std::string& key) const;
  // The value as validated, or JSON null when the key is absent or "auto".
  const nlohmann::json& raw_or_null(const std::string& key) const;

  const nlohmann::json& values() const { return values_; }
  // File and JSON path of this section, for messages ("scenes/a.json: stabilizer").
  const std::string& where() const { return where_; }

 private:
  const nlohmann::json& at(const std::string& key) const;
  nlohmann::json values_ = nlohmann::json::object();
  std::string where_;
};

// Checks `section` (without its "plugin" key) against `keys`, fills defaults
// and converts quantities to SI. `what` names the section in messages
// ("plugin \"sfa\"", "a box object"). `where` is "FILE: json.path" (or a
// bare "FILE" for a document's top level). Throws SceneError naming
// `where` + key.
BOOST_SYMBOL_VISIBLE Config validate_config(const nlohmann::json& section, const ConfigKey* keys,
                                            std::size_t key_count, const std::string& where,
                                            const std::string& what);

// The key of `keys` a path below a section names: "kv", or "position.1"
// (one element of a vector key, returned as a quantity of its unit). Empty
// when it names none: what a --set of that path writes is then not a key.
BOOST_SYMBOL_VISIBLE std::optional<ConfigKey> find_key(std::span<const ConfigKey> keys, std::string_view path);

}  // namespace haptic
