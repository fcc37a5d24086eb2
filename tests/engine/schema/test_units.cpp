// Unit strings to SI (engine/src/units.cpp).
#include <cmath>
#include <numbers>
#include <string>

#include <catch2/catch.hpp>

#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace {

using haptic::Dimension;
using nlohmann::json;

constexpr Dimension kStiffness{1, 0, -2}, kDamping{1, 0, -1}, kLength{0, 1, 0},
    kFrequency{0, 0, -1}, kAcceleration{0, 1, -2}, kForce{1, 1, -2}, kNone{};

template <class F>
std::string unit_error(F&& f) {
  try {
    f();
  } catch (const haptic::UnitError& e) {
    return e.what();
  }
  FAIL("no UnitError was thrown");
  return {};
}

}  // namespace

TEST_CASE("quantity strings convert to SI", "[units]") {
  struct Case {
    const char* text;
    double si;
    Dimension dimension;
  };
  const Case cases[] = {
      {"5 N/mm", 5000.0, kStiffness},
      {"0.8 N/mm", 800.0, kStiffness},
      {"0.03 mm", 3e-5, kLength},
      {"1 kHz", 1000.0, kFrequency},
      {"0.5 N*s/m", 0.5, kDamping},
      {"0.5 N·s/m", 0.5, kDamping},
      {"0.5 N s / m", 0.5, kDamping},
      {"9.81 m/s^2", 9.81, kAcceleration},
      {"1 kg*m/s^2", 1.0, kForce},
      {"2 mN", 2e-3, kForce},
      {"-3 cm", -0.03, kLength},
      {"+4um", 4e-6, kLength},
      {"1e3 mm", 1.0, kLength},
      {"12 µm", 1.2e-5, kLength},
      {"1 in", 0.0254, kLength},
      {"180 deg", std::numbers::pi, kNone},
      {"50 %", 0.5, kNone},
      {"7", 7.0, kNone},
      {"  2 s  ", 2.0, {0, 0, 1}},
      {"3 1/s", 3.0, kFrequency},
  };
  for (const auto& c : cases) {
    INFO(c.text);
    const haptic::Quantity q = haptic::parse_quantity(c.text);
    CHECK(q.si == Approx(c.si).epsilon(1e-12));
    CHECK(q.dimension == c.dimension);
  }
  const haptic::Quantity inf = haptic::parse_quantity("inf m");
  CHECK(std::isinf(inf.si));
  CHECK(inf.si > 0);
  CHECK(inf.dimension == kLength);
  CHECK(haptic::parse_quantity("-infinity").si < 0);
}

TEST_CASE("unit expressions have dimensions", "[units]") {
  CHECK(haptic::parse_dimension("m/s^2") == kAcceleration);
  CHECK(haptic::parse_dimension("N/m") == kStiffness);
  CHECK(haptic::parse_dimension("N*s/m") == kDamping);
  CHECK(haptic::parse_dimension("kg*m^2/s^2") == Dimension{1, 2, -2});
  CHECK(haptic::parse_dimension("s^-1") == kFrequency);
  CHECK(haptic::parse_dimension("1") == kNone);
  CHECK(haptic::parse_dimension("") == kNone);
  CHECK(haptic::describe_dimension(kStiffness) == "stiffness (N/m)");
  CHECK(haptic::describe_dimension(kAcceleration) == "acceleration (m/s^2)");
  CHECK(haptic::describe_dimension(Dimension{2, 0, 0}) == "quantity of kg^2 m^0 s^0");
}

TEST_CASE("bad unit strings say what is wrong", "[units][errors]") {
  CHECK(unit_error([] { haptic::parse_quantity("5 furlongs"); }) ==
        "cannot read the unit of \"5 furlongs\": unknown unit \"furlongs\"");
  CHECK(unit_error([] { haptic::parse_quantity("stiff"); }) == "\"stiff\" does not start with a number");
  CHECK(unit_error([] { haptic::parse_quantity(""); }) == "an empty string is not a quantity");
  CHECK(unit_error([] { haptic::parse_quantity("5 N//m"); }) ==
        "cannot read the unit of \"5 N//m\": two '/' in a row");
  CHECK(unit_error([] { haptic::parse_quantity("5 N/"); }) ==
        "cannot read the unit of \"5 N/\": nothing after '/'");
  CHECK(unit_error([] { haptic::parse_quantity("5 m^x"); }) ==
        "cannot read the unit of \"5 m^x\": exponent after '^' is not an integer");
  // Found by the unit fuzzer (tests/fuzz/regressions/units): exponents that
  // overflowed the dimension's int sums.
  CHECK(unit_error([] { haptic::parse_quantity("5 m^2147483647"); }) ==
        "cannot read the unit of \"5 m^2147483647\": exponent 2147483647 is out of range (at most 12 either way)");
  CHECK(unit_error([] { haptic::parse_dimension("m^12 m^12"); }) ==
        "cannot read the unit of \"m^12 m^12\": the unit's power of kg, m or s is beyond 12");
  CHECK(haptic::parse_dimension("m^12/s^12") == Dimension{0, 12, -12});
  CHECK(unit_error([] { haptic::parse_quantity("5 Nm"); }) ==
        "cannot read the unit of \"5 Nm\": unknown unit \"Nm\"");
  CHECK(unit_error([] { haptic::parse_dimension("N/parsec"); }) ==
        "cannot read the unit of \"N/parsec\": unknown unit \"parsec\"");
}

TEST_CASE("to_si checks the dimension against the expected unit", "[units]") {
  CHECK(haptic::to_si(json(800.0), "N/m", "w") == 800.0);   // numbers are SI already
  CHECK(haptic::to_si(json("0.8 N/mm"), "N/m", "w") == Approx(800.0));
  CHECK(haptic::to_si(json("800"), "N/m", "w") == 800.0);   // a bare number is SI too
  CHECK(haptic::to_si(json("90 deg"), "rad", "w") == Approx(std::numbers::pi / 2));
  CHECK(haptic::to_si(json("2 ms"), "s", "w") == Approx(0.002));
  CHECK(haptic::to_si(json("0.5 N*s/m"), "N*s/m", "w") == 0.5);

  CHECK(unit_error([] { haptic::to_si(json("5 mm"), "N/m", "a.json: k"); }) ==
        "a.json: k: expected a stiffness (N/m), found \"5 mm\" (a length (m))");
  CHECK(unit_error([] { haptic::to_si(json("1 N"), "m/s^2", "a.json: g"); }) ==
        "a.json: g: expected an acceleration (m/s^2), found \"1 N\" (a force (N))");
  // A dimensionless unit is not a bare number: "5 deg" is no length.
  CHECK(unit_error([] { haptic::to_si(json("5 deg"), "m", "a.json: r"); }) ==
        "a.json: r: expected a length (m), found \"5 deg\" (a dimensionless number)");
  CHECK(unit_error([] { haptic::to_si(json(true), "s", "a.json: t"); }) ==
        "a.json: t: expected a time (s) as a number in SI or a string with a unit such as \"2 s\", "
        "found true");
  CHECK(unit_error([] { haptic::to_si(json::array({1, 2}), "1", "a.json: f"); }) ==
        "a.json: f: expected a dimensionless number, found [1,2]");
  CHECK(unit_error([] { haptic::to_si(json("5 furlongs"), "m", "a.json: x"); }) ==
        "a.json: x: cannot read the unit of \"5 furlongs\": unknown unit \"furlongs\"");
}

TEST_CASE("NaN is refused as a quantity", "[units]") {
  try {
    haptic::to_si(nlohmann::json("nan mm"), "m", "scene.json: device.initial_position.1");
    FAIL("no error");
  } catch (const haptic::UnitError& e) {
    CHECK(std::string(e.what()) ==
          "scene.json: device.initial_position.1: expected a length (m), found \"nan mm\" (not a number)");
  }
}
