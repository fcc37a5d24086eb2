// Plugin "extended_sfa" against seed §VI: k_de on the first pressing path,
// the switch to SFA without a force jump, and the release that reaches zero
// at the shifted boundary of eq. (7).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "alloc_counter.hpp"
#include "common/sfa_config.hpp"
#include "common/sfa_stabilizer.hpp"
#include "../scripted_wall.hpp"

using namespace haptic;
using namespace haptic::plugins::stabilizers;
using haptic::test::ScriptedWall;

namespace {

SfaParameters parameters(const nlohmann::json& section, const DeviceInfo& dev) {
  const Config c =
      validate_config(section, extended_sfa_keys().data(), extended_sfa_keys().size(), "test.json: stabilizer", "extended_sfa");
  PluginContext ctx;
  ctx.config = &c;
  ctx.device = &dev;
  return sfa_parameters(ctx, true);
}

// Least-squares slope of f over e.
double slope(const std::vector<double>& e, const std::vector<double>& f) {
  double me = 0, mf = 0;
  for (std::size_t i = 0; i < e.size(); ++i) me += e[i], mf += f[i];
  me /= e.size();
  mf /= f.size();
  double num = 0, den = 0;
  for (std::size_t i = 0; i < e.size(); ++i) num += (e[i] - me) * (f[i] - mf), den += (e[i] - me) * (e[i] - me);
  return num / den;
}

}  // namespace

TEST_CASE("extended_sfa's first pressing path has the slope k_de", "[extended_sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m, kde = 5000.0;
  auto s = test::load_stabilizer("extended_sfa", {{"kv", "0.8 N/mm"}}, dev);
  ScriptedWall wall({kde, 0.0, 0.0});
  std::vector<double> es, fs;
  // From free space at 20 mm/s to 1.2 mm, quantized.
  for (int n = 0; n < 80; ++n) {
    const double e = test::quantize(-0.3e-3 + 20e-3 * n * 1e-3, q);
    const double f = s->compute(wall.tick(e)).y();
    if (e > 0) {
      CHECK(f == Approx(kde * e));
      es.push_back(e);
      fs.push_back(f);
    } else {
      CHECK(f == 0.0);
    }
  }
  CHECK(slope(es, fs) == Approx(kde).epsilon(1e-9));
  CHECK(test::signal(*s, "phase") == static_cast<double>(SfaPhase::first_press));
}

TEST_CASE("extended_sfa switches to SFA without a jump and releases to zero at the shifted boundary",
          "[extended_sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m, kde = 5000.0;
  const SfaParameters p = parameters(nlohmann::json::object(), dev);
  const double kv = p.kv_N_per_m;
  SfaStabilizer s(p);
  ScriptedWall wall({kde, 0.0, 0.0});
  // Press to e_i = 1.2 mm.
  double e = 0.0;
  for (int n = 1; n <= 40; ++n) s.compute(wall.tick(e = n * q));
  const double e_i = e, f_i = kde * e_i;
  CHECK(test::signal(s, "force_N") == Approx(f_i));
  // Release at 30 mm/s (one count per sample) out through the boundary.
  const double boundary = (kv * e_i - f_i) / kv;  // eq. (7), in penetration coordinates
  REQUIRE(boundary < 0.0);
  double f_prev = f_i;
  bool ended = false;
  for (int n = 1; n < 400 && !ended; ++n) {
    e = e_i - n * q;
    const double f = s.compute(wall.tick(e)).y();
    INFO("e = " << e);
    // The release follows the line through (e_i, f_i) with slope k_v, inside
    // the boundary and beyond it (no contact reported there).
    CHECK(f == Approx(std::max(0.0, f_i + kv * (e - e_i))).margin(1e-12));
    CHECK(f_prev - f <= kv * q * (1 + 1e-9));  // no jump, at the switch or on leaving
    if (n == 1) {
      CHECK(test::signal(s, "phase") == static_cast<double>(SfaPhase::releasing));
      CHECK(test::signal(s, "offset_N") == Approx(f_i - kv * e_i));
      CHECK(test::signal(s, "shifted_boundary_m") == Approx(boundary));
      CHECK(test::signal(s, "boundary_shift_m") == Approx(-boundary));
      CHECK(test::signal(s, "displayed_stiffness_N_per_m") == Approx(kde));
    }
    if (f == 0.0) {
      ended = true;
      CHECK(e <= boundary + 1e-12);
      CHECK(e > boundary - q - 1e-12);
      CHECK(test::signal(s, "contacts") == 0.0);
    }
    f_prev = f;
  }
  CHECK(ended);
  // After the first path the shift is (k_de/k_v - 1)*e_i outward.
  CHECK(-boundary == Approx((kde / kv - 1.0) * e_i));
}

TEST_CASE("extended_sfa runs SFA from the second pressing path", "[extended_sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m, kde = 5000.0;
  const SfaParameters p = parameters(nlohmann::json::object(), dev);
  SfaStabilizer s(p);
  ScriptedWall wall({kde, 0.0, 0.0});
  for (int n = 1; n <= 40; ++n) s.compute(wall.tick(n * q));      // press to 1.2 mm
  for (int n = 1; n <= 10; ++n) s.compute(wall.tick((40 - n) * q));  // release to 0.9 mm
  const double offset = test::signal(s, "offset_N");
  CHECK(offset == Approx((kde - p.kv_N_per_m) * 40 * q));
  // Press again: k_d of the first path = k_de, so eq. (4) adds +alpha.
  const double f = s.compute(wall.tick(31 * q)).y();
  const double alpha = q * (p.kp_N_per_m - p.kv_N_per_m);
  CHECK(test::signal(s, "offset_N") == Approx(offset + alpha));
  CHECK(f == Approx(p.kv_N_per_m * 31 * q + offset + alpha));
  CHECK(test::signal(s, "pressing_paths") == 2.0);
  // Further samples of the path: slope k_v (first_sample reading).
  const double f2 = s.compute(wall.tick(32 * q)).y();
  CHECK(f2 - f == Approx(p.kv_N_per_m * q));
}

TEST_CASE("extended_sfa gives k_de to a contact from free space, k_v to a bounce", "[extended_sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m;
  const SfaParameters p = parameters({{"free_space_time", "50 ms"}}, dev);
  REQUIRE(p.free_space_time_s == Approx(0.05));
  SfaStabilizer s(p);
  ScriptedWall wall({5000.0, 0.0, 0.0});
  for (int n = 1; n <= 40; ++n) s.compute(wall.tick(n * q));
  // Leave fast, far past the shifted boundary, and come back 40 ms later: a
  // bounce of the same touch, rendered on SFA's k_v line without offset.
  for (int n = 0; n < 40; ++n) CHECK(s.compute(wall.tick(-20e-3)).y() == 0.0);
  CHECK(test::signal(s, "contacts") == 0.0);
  CHECK(s.compute(wall.tick(q)).y() == Approx(p.kv_N_per_m * q));
  CHECK(test::signal(s, "phase") == static_cast<double>(SfaPhase::pressing));
  CHECK(test::signal(s, "offset_N") == 0.0);
  // Away for longer than free_space_time: a new contact from free space.
  for (int n = 0; n < 60; ++n) s.compute(wall.tick(-20e-3));
  CHECK(s.compute(wall.tick(q)).y() == Approx(5000.0 * q));
  CHECK(test::signal(s, "phase") == static_cast<double>(SfaPhase::first_press));
}

TEST_CASE("extended_sfa's compute does not allocate", "[extended_sfa][alloc]") {
  const DeviceInfo dev = test::phantom_like();
  SfaStabilizer s(parameters(nlohmann::json::object(), dev));
  ScriptedWall wall({5000.0, 0.0, 0.0});
  s.compute(wall.tick(1e-4));
  test::AllocationScope scope;
  for (int n = 0; n < 300; ++n) s.compute(wall.tick(test::quantize(1e-3 * std::sin(n * 0.02), 3e-5)));
  CHECK(scope.allocations() == 0);
}
