// Plugin "virtual_coupling": on a rigid wall a spring-damper of k_c, b_c;
// the coupling derived from the device; the implicit tool adds no energy.
#include <catch2/catch.hpp>

#include <cmath>

#include "alloc_counter.hpp"
#include "haptic/errors.hpp"
#include "virtual_coupling_stabilizer.hpp"
#include "../scripted_wall.hpp"

using namespace haptic;
using namespace haptic::plugins::virtual_coupling;
using haptic::test::ScriptedWall;

TEST_CASE("virtual_coupling on a rigid wall is a spring-damper of k_c, b_c", "[virtual_coupling]") {
  const DeviceInfo dev = test::phantom_like();
  // Defaults: b_c = 0.2*b_m = 0.1 N*s/m, k_c = 0.9*2*(b_m - b_c)/T = 720 N/m.
  auto s = test::load_stabilizer("virtual_coupling", nlohmann::json::object(), dev);
  ScriptedWall wall({1e10, 0.0, 0.0});  // rigid
  const double kc = 720.0, bc = 0.1;
  // Least squares f = k*e + b*de/dt over a scripted press-release sequence.
  double see = 0, sev = 0, svv = 0, sef = 0, svf = 0;
  double e_prev = 0.0;
  for (int n = 1; n < 600; ++n) {
    const double e = 1e-3 + 0.8e-3 * std::sin(n * 0.03);
    const double f = s->compute(wall.tick(e)).y();
    const double v = (e - e_prev) / 1e-3;
    e_prev = e;
    if (n < 3) continue;
    CHECK(f == Approx(kc * e + bc * v).epsilon(1e-5));
    see += e * e, sev += e * v, svv += v * v, sef += e * f, svf += v * f;
  }
  const double det = see * svv - sev * sev;
  CHECK((sef * svv - svf * sev) / det == Approx(kc).epsilon(1e-5));
  CHECK((svf * see - sef * sev) / det == Approx(bc).epsilon(1e-4));
  CHECK(test::signal(*s, "coupling_stiffness_N_per_m") == Approx(kc));
  CHECK(std::abs(test::signal(*s, "tool_penetration_m")) < 1e-9);
}

TEST_CASE("virtual_coupling on a soft wall is the series of wall and coupling", "[virtual_coupling]") {
  VirtualCouplingStabilizer s({1000.0, 0.0, 0.0});
  ScriptedWall wall({3000.0, 0.0, 0.0});
  double f = 0.0;
  for (int n = 0; n < 10; ++n) f = s.compute(wall.tick(2e-3)).y();
  CHECK(f == Approx(2e-3 * 3000.0 * 1000.0 / 4000.0));
  CHECK(test::signal(s, "tool_penetration_m") == Approx(0.5e-3));
}

TEST_CASE("virtual_coupling derives k_c from the device, with delay", "[virtual_coupling]") {
  DeviceInfo dev = test::phantom_like();
  dev.delay_samples = 1;
  dev.damping_N_s_per_m = 1.0;
  auto s = test::load_stabilizer("virtual_coupling", {{"coupling_damping", "0.25 N*s/m"},
                                                      {"stiffness_margin", 1.0}}, dev);
  ScriptedWall wall({1e10, 0.0, 0.0});
  s->compute(wall.tick(1e-3));
  CHECK(test::signal(*s, "coupling_stiffness_N_per_m") == Approx(2.0 * 0.75 / 3e-3));

  CHECK_THROWS_WITH(test::load_stabilizer("virtual_coupling", {{"coupling_damping", "1.5 N*s/m"}}, dev),
                    Catch::Contains("stabilizer.coupling_damping") && Catch::Contains("below"));
  dev.damping_N_s_per_m = NAN;
  CHECK_THROWS_WITH(test::load_stabilizer("virtual_coupling", nlohmann::json::object(), dev),
                    Catch::Contains("stabilizer.coupling_damping") && Catch::Contains("damping"));
  CHECK_NOTHROW(test::load_stabilizer("virtual_coupling",
                                      {{"coupling_damping", "0.1 N*s/m"}, {"coupling_stiffness", "0.5 N/mm"}}, dev));
}

TEST_CASE("virtual_coupling's implicit tool adds no energy", "[virtual_coupling]") {
  // A heavy tool between an undamped coupling and an undamped wall, the
  // device held still: the continuous system would oscillate forever with
  // constant energy; backward Euler may only lose energy.
  const CouplingParameters p{2000.0, 0.0, 0.05};
  CoupledTool tool;
  const double K = 5000.0, T = 1e-3, e_d = 2e-3;
  tool.begin(e_d, 0.5, T);  // arrives moving
  double previous = INFINITY;
  for (int n = 0; n < 2000; ++n) {
    tool.step(p, K, 0.0, e_d, 0.0, T);
    const double e = tool.penetration_m(), v = tool.rate_m_per_s();
    const double energy = 0.5 * p.tool_mass_kg * v * v + 0.5 * p.stiffness_N_per_m * (e_d - e) * (e_d - e) +
                          (e > 0 ? 0.5 * K * e * e : 0.0);
    CHECK(energy <= previous * (1 + 1e-12));
    previous = energy;
  }
}

TEST_CASE("virtual_coupling's compute does not allocate", "[virtual_coupling][alloc]") {
  VirtualCouplingStabilizer s({700.0, 0.1, 0.01});
  ScriptedWall wall({5000.0, 0.0, 0.0});
  s.compute(wall.tick(1e-4));
  test::AllocationScope scope;
  for (int n = 0; n < 100; ++n) s.compute(wall.tick(1e-3 * std::sin(n * 0.1)));
  CHECK(scope.allocations() == 0);
}
