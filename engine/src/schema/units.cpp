#include "haptic/units.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "haptic/errors.hpp"
#include "hints.hpp"

namespace haptic {
namespace {

struct UnitSymbol {
  std::string_view symbol;
  double scale;  // to SI
  Dimension dimension;
};

constexpr Dimension kLength{0, 1, 0}, kMass{1, 0, 0}, kTime{0, 0, 1}, kFrequency{0, 0, -1},
    kForce{1, 1, -2}, kEnergy{1, 2, -2}, kPower{1, 2, -3}, kNone{0, 0, 0};

constexpr std::array kSymbols{
    UnitSymbol{"m", 1.0, kLength},       UnitSymbol{"mm", 1e-3, kLength},
    UnitSymbol{"cm", 1e-2, kLength},     UnitSymbol{"um", 1e-6, kLength},
    UnitSymbol{"µm", 1e-6, kLength},     UnitSymbol{"km", 1e3, kLength},
    UnitSymbol{"in", 0.0254, kLength},   UnitSymbol{"kg", 1.0, kMass},
    UnitSymbol{"g", 1e-3, kMass},        UnitSymbol{"mg", 1e-6, kMass},
    UnitSymbol{"s", 1.0, kTime},         UnitSymbol{"ms", 1e-3, kTime},
    UnitSymbol{"us", 1e-6, kTime},       UnitSymbol{"µs", 1e-6, kTime},
    UnitSymbol{"min", 60.0, kTime},      UnitSymbol{"Hz", 1.0, kFrequency},
    UnitSymbol{"kHz", 1e3, kFrequency},  UnitSymbol{"N", 1.0, kForce},
    UnitSymbol{"mN", 1e-3, kForce},      UnitSymbol{"kN", 1e3, kForce},
    UnitSymbol{"J", 1.0, kEnergy},       UnitSymbol{"mJ", 1e-3, kEnergy},
    UnitSymbol{"W", 1.0, kPower},        UnitSymbol{"mW", 1e-3, kPower},
    UnitSymbol{"rad", 1.0, kNone},       UnitSymbol{"deg", std::numbers::pi / 180.0, kNone},
    UnitSymbol{"1", 1.0, kNone},         UnitSymbol{"%", 1e-2, kNone},
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// No physical unit of a scene needs more than this power of kg, m or s.
constexpr int kMaxExponent = 12;

// Scale and dimension of a unit expression: factors joined by '*', '·' or
// spaces; '/' divides by the factor right after it; '^n' raises a factor.
std::pair<double, Dimension> parse_unit(std::string_view unit, std::string_view whole) {
  double scale = 1.0;
  Dimension dim;
  std::size_t i = 0;
  bool divide = false;
  bool expect_factor = true;
  auto fail = [&](const std::string& why) -> UnitError {
    return UnitError("cannot read the unit of \"" + std::string(whole) + "\": " + why);
  };
  while (i < unit.size()) {
    const char c = unit[i];
    if (std::isspace(static_cast<unsigned char>(c)) || c == '*') { ++i; continue; }
    if (unit.compare(i, 2, "·") == 0) { i += 2; continue; }
    if (c == '/') {
      if (divide) throw fail("two '/' in a row");
      divide = true;
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < unit.size() && unit[j] != '*' && unit[j] != '/' && unit[j] != '^' &&
           !std::isspace(static_cast<unsigned char>(unit[j])) && unit.compare(j, 2, "·") != 0)
      ++j;
    const std::string_view symbol = unit.substr(i, j - i);
    const UnitSymbol* found = nullptr;
    for (const auto& s : kSymbols)
      if (s.symbol == symbol) found = &s;
    if (!found) throw fail("unknown unit \"" + std::string(symbol) + "\"");
    int power = 1;
    if (j < unit.size() && unit[j] == '^') {
      ++j;
      const char* begin = unit.data() + j;
      auto [end, ec] = std::from_chars(begin, unit.data() + unit.size(), power);
      if (ec != std::errc()) throw fail("exponent after '^' is not an integer");
      if (std::abs(power) > kMaxExponent)
        throw fail("exponent " + std::to_string(power) + " is out of range (at most " +
                   std::to_string(kMaxExponent) + " either way)");
      j += static_cast<std::size_t>(end - begin);
    }
    if (divide) power = -power;
    scale *= std::pow(found->scale, power);
    dim.mass += found->dimension.mass * power;
    dim.length += found->dimension.length * power;
    dim.time += found->dimension.time * power;
    // Bounded exponents keep the sums far from int overflow, however long the text.
    if (std::max({std::abs(dim.mass), std::abs(dim.length), std::abs(dim.time)}) > kMaxExponent)
      throw fail("the unit's power of kg, m or s is beyond " + std::to_string(kMaxExponent));
    divide = false;
    expect_factor = false;
    i = j;
  }
  if (divide) throw fail("nothing after '/'");
  (void)expect_factor;
  return {scale, dim};
}

// The number of a quantity string and the unit text after it.
struct SplitQuantity {
  Quantity quantity;
  bool has_unit = false;  // false for a bare number such as "5"
};

// The length of the number `s` starts with (0 when none), its value in `value`.
std::size_t number_length(std::string_view s, double& value) {
  if (s.starts_with("inf") || s.starts_with("+inf")) {
    value = std::numeric_limits<double>::infinity();
    const std::size_t sign = s.starts_with("+") ? 1 : 0;
    return sign + (s.substr(sign).starts_with("infinity") ? 8 : 3);
  }
  if (s.starts_with("-inf")) {
    value = -std::numeric_limits<double>::infinity();
    return s.substr(1).starts_with("infinity") ? 9 : 4;
  }
  const char* first = s.starts_with('+') ? s.data() + 1 : s.data();
  const auto [end, ec] = std::from_chars(first, s.data() + s.size(), value);
  return ec == std::errc() ? static_cast<std::size_t>(end - s.data()) : 0;
}

SplitQuantity split_quantity(std::string_view text) {
  const std::string_view s = trim(text);
  if (s.empty()) throw UnitError("an empty string is not a quantity");
  double value = 0.0;
  const std::size_t used = number_length(s, value);
  if (used == 0) throw UnitError("\"" + std::string(text) + "\" does not start with a number");
  const std::string_view unit = trim(s.substr(used));
  const auto [scale, dim] = parse_unit(unit, text);
  return {{value * scale, dim}, !unit.empty()};
}

using schema::with_article;

}  // namespace

Dimension parse_dimension(std::string_view unit) {
  unit = trim(unit);
  if (unit.empty()) return {};
  return parse_unit(unit, unit).second;
}

Quantity parse_quantity(std::string_view text) { return split_quantity(text).quantity; }

WrittenQuantity split_written_quantity(std::string_view text) {
  const std::string_view s = trim(text);
  double value = 0.0;
  const std::size_t used = number_length(s, value);
  return {std::string(s.substr(0, used)), std::string(trim(s.substr(used)))};
}

std::string describe_dimension(const Dimension& d) {
  struct Named { Dimension dim; const char* name; };
  static constexpr std::array names{
      Named{{1, 0, -2}, "stiffness (N/m)"}, Named{{1, 0, -1}, "damping (N*s/m)"},
      Named{{0, 1, 0}, "length (m)"},        Named{{0, 1, -1}, "velocity (m/s)"},
      Named{{0, 1, -2}, "acceleration (m/s^2)"}, Named{{1, 1, -2}, "force (N)"},
      Named{{1, 1, -3}, "force rate (N/s)"}, Named{{0, 0, 1}, "time (s)"},
      Named{{0, 0, -1}, "frequency (Hz)"},   Named{{1, 0, 0}, "mass (kg)"},
      Named{{1, 2, -2}, "energy (J)"},       Named{{1, 2, -3}, "power (W)"},
      Named{{0, 0, 0}, "dimensionless number"},
  };
  for (const auto& n : names)
    if (n.dim == d) return n.name;
  return "quantity of kg^" + std::to_string(d.mass) + " m^" + std::to_string(d.length) + " s^" +
         std::to_string(d.time);
}

double to_si(const nlohmann::json& value, std::string_view unit, const std::string& where) {
  const Dimension expected = parse_dimension(unit);
  if (value.is_number()) return value.get<double>();
  if (!value.is_string()) {
    const std::string example = expected == Dimension{} ? "" :
        " as a number in SI or a string with a unit such as \"2 " + std::string(trim(unit)) + "\"";
    throw UnitError(where + ": expected " + with_article(describe_dimension(expected)) + example +
                    ", found " + value.dump());
  }
  const std::string text = value.get<std::string>();
  SplitQuantity q;
  try {
    q = split_quantity(text);
  } catch (const UnitError& e) {
    throw UnitError(where + ": " + e.what());
  }
  // A bare number ("5") is SI like a JSON number; a dimensionless unit
  // ("5 deg", "50 %") is not a length or a stiffness.
  const bool bare_number = !q.has_unit;
  if (!(q.quantity.dimension == expected) && !bare_number)
    throw UnitError(where + ": expected " + with_article(describe_dimension(expected)) +
                    ", found \"" + text + "\" (" +
                    with_article(describe_dimension(q.quantity.dimension)) + ")");
  // "nan" parses as a number but is never a quantity: it would reach the
  // device as a NaN position or force.
  if (std::isnan(q.quantity.si))
    throw UnitError(where + ": expected " + with_article(describe_dimension(expected)) +
                    ", found \"" + text + "\" (not a number)");
  return q.quantity.si;
}

DisplayUnit display_unit(std::string_view si_unit) {
  struct Shown { Dimension dim; const char* symbol; double per_si; };
  // A person's scale for the quantities of a haptic scene (the tables print the same).
  static constexpr std::array shown{
      Shown{{1, 0, -2}, "N/mm", 1e-3}, Shown{{0, 1, 0}, "mm", 1e3}, Shown{{0, 1, -1}, "mm/s", 1e3},
      Shown{{1, 2, -2}, "mJ", 1e3},     Shown{{0, 0, 0}, "", 1.0},
  };
  const Dimension d = parse_dimension(si_unit);
  for (const auto& s : shown)
    if (s.dim == d) return {s.symbol, s.per_si};
  return {std::string(trim(si_unit)), 1.0};
}

std::string readable_quantity(double si, std::string_view si_unit) {
  const DisplayUnit u = display_unit(si_unit);
  std::ostringstream out;
  const double v = si * u.per_si;
  if (std::isinf(v)) out << (v < 0 ? "-inf" : "inf");
  else out << v;
  if (!u.symbol.empty()) out << ' ' << u.symbol;
  return out.str();
}

bool needs_unit(const nlohmann::json& value, std::string_view si_unit) {
  if (parse_dimension(si_unit) == Dimension{}) return false;
  double v = 0.0;
  if (value.is_number()) {
    v = value.get<double>();
  } else if (value.is_string()) {
    try {
      const SplitQuantity q = split_quantity(value.get<std::string>());
      if (q.has_unit) return false;
      v = q.quantity.si;
    } catch (const UnitError&) {
      return false;  // not a number at all: the key's own check says what is wrong
    }
  } else {
    return false;
  }
  return v != 0.0;
}

std::string needs_unit_message(const std::string& where, const std::string& number, std::string_view si_unit,
                               const std::string& example_prefix) {
  const std::string kind = describe_dimension(parse_dimension(si_unit));
  const std::string noun = kind.substr(0, kind.find(" ("));
  return where + ": " + with_article(noun) + " needs its unit on the command line (bare, " + number +
         " would be " + number + " " + std::string(trim(si_unit)) + "), e.g. " + example_prefix + "\"" + number +
         " " + display_unit(si_unit).symbol + "\"";
}

double command_line_quantity(const std::string& text, std::string_view si_unit, const std::string& where,
                             const std::string& example_prefix) {
  if (needs_unit(nlohmann::json(text), si_unit))
    throw UnitError(needs_unit_message(where, std::string(trim(text)), si_unit, example_prefix));
  return to_si(nlohmann::json(text), si_unit, where);
}

}  // namespace haptic
