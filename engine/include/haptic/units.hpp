#pragma once
// Quantities with units at the edges of the engine. Inside, everything is SI
// (m, kg, s, N, N/m, N*s/m, Hz); scenes may write "5 N/mm", "0.03 mm",
// "1 kHz", "0.5 N*s/m" and this file turns them into SI numbers.
#include <string>
#include <string_view>

#include <boost/config.hpp>
#include <nlohmann/json.hpp>

namespace haptic {

// Exponents of mass (kg), length (m) and time (s). N/m is {1, 0, -2}.
struct Dimension {
  int mass = 0;
  int length = 0;
  int time = 0;
  friend bool operator==(const Dimension&, const Dimension&) = default;
};

struct Quantity {
  double si = 0.0;  // value in SI units
  Dimension dimension;
};

// The dimension of a unit expression such as "N/m", "N*s/m", "m/s^2" or "1"
// (dimensionless). Throws UnitError for unknown symbols.
BOOST_SYMBOL_VISIBLE Dimension parse_dimension(std::string_view unit);

// "5 N/mm" -> {5000, N/m}. A bare number is dimensionless.
BOOST_SYMBOL_VISIBLE Quantity parse_quantity(std::string_view text);

// A JSON value (number = already SI, string = quantity with unit) converted
// to SI and checked against `unit` (e.g. "N/m"). `where` names the value in
// messages (file and JSON path). Throws UnitError.
BOOST_SYMBOL_VISIBLE double to_si(const nlohmann::json& value, std::string_view unit,
                                  const std::string& where);

// A human name of a dimension: "stiffness (N/m)", "length (m)", ...
BOOST_SYMBOL_VISIBLE std::string describe_dimension(const Dimension& d);

}  // namespace haptic
