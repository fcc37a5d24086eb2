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

// A quantity's text split where its number ends, both parts trimmed and the
// unit not parsed: "5 N/mm" -> {"5", "N/mm"}, "2s" -> {"2", "s"}, "inf mm" ->
// {"inf", "mm"}, "5" -> {"5", ""}, "N/mm" -> {"", "N/mm"}.
struct WrittenQuantity {
  std::string number;
  std::string unit;
};
BOOST_SYMBOL_VISIBLE WrittenQuantity split_written_quantity(std::string_view text);

// A JSON value (number = already SI, string = quantity with unit) converted
// to SI and checked against `unit` (e.g. "N/m"). `where` names the value in
// messages (file and JSON path). Throws UnitError.
BOOST_SYMBOL_VISIBLE double to_si(const nlohmann::json& value, std::string_view unit,
                                  const std::string& where);

// A human name of a dimension: "stiffness (N/m)", "length (m)", ...
BOOST_SYMBOL_VISIBLE std::string describe_dimension(const Dimension& d);

// The unit a person reads a quantity of SI unit `si_unit` in, and its factor
// from SI: a stiffness in N/mm, a length or a speed in mm, an energy in mJ;
// the SI unit itself for the rest ("N/m" -> {"N/mm", 1e-3}).
struct DisplayUnit {
  std::string symbol;  // "" for a dimensionless number
  double per_si = 1.0;
};
BOOST_SYMBOL_VISIBLE DisplayUnit display_unit(std::string_view si_unit);
// `si` in its display unit: "0.8 N/mm", "5 mm", "inf mm", "0.3" (dimensionless).
BOOST_SYMBOL_VISIBLE std::string readable_quantity(double si, std::string_view si_unit);

// On the command line a dimensional value carries its unit: a bare number
// (JSON or text, "0.8") other than 0 would silently be SI (0.8 N/m). True
// for such a bare number where `si_unit` is not dimensionless.
BOOST_SYMBOL_VISIBLE bool needs_unit(const nlohmann::json& value, std::string_view si_unit);
// A command-line value of unit `si_unit`, in SI: "2 s", "2s", "0.8 N/mm", a
// bare 0. A bare number is refused: "WHERE: a time needs its unit on the
// command line (bare, 2 would be 2 s), e.g. EXAMPLE_PREFIX"2 s"". Throws UnitError.
BOOST_SYMBOL_VISIBLE double command_line_quantity(const std::string& text, std::string_view si_unit,
                                                  const std::string& where, const std::string& example_prefix);
// The message of that refusal, for callers that check a value themselves.
BOOST_SYMBOL_VISIBLE std::string needs_unit_message(const std::string& where, const std::string& number,
                                                    std::string_view si_unit, const std::string& example_prefix);

}  // namespace haptic
