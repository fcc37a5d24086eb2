// Plugin "sfa" against seed eqs. (3)-(5) on scripted, quantized
// penetration sequences. The test keeps its own bookkeeping of pressing
// paths (sign of the last non-zero change of e) and of k_d, and predicts
// every offset change from the equations.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "alloc_counter.hpp"
#include "common/sfa_config.hpp"
#include "common/sfa_stabilizer.hpp"
#include "haptic/errors.hpp"
#include "../scripted_wall.hpp"

using namespace haptic;
using namespace haptic::plugins::stabilizers;
using haptic::test::ScriptedWall;

namespace {

Config sfa_config(const nlohmann::json& section) {
  return validate_config(section, sfa_keys().data(), sfa_keys().size(), "test.json: stabilizer", "plugin \"sfa\"");
}

SfaParameters parameters(const nlohmann::json& section, const DeviceInfo& dev) {
  const Config c = sfa_config(section);
  PluginContext ctx;
  ctx.config = &c;
  ctx.device = &dev;
  return sfa_parameters(ctx, false);
}

// A slow in-contact oscillation: 2 mm +- 0.5 mm at 2 Hz (6 mm/s peak, so
// most samples repeat the last encoder count), quantized to 0.03 mm.
double wobble(int n, double q) {
  const double t = n * 1e-3;
  return test::quantize(2e-3 + 0.5e-3 * std::sin(2 * M_PI * 2.0 * t), q);
}

// Oracle for eqs. (4)-(5): tracks paths from the sign of the last non-zero
// change of e and predicts the offset.
struct Oracle {
  double kp, kv, kde, max_offset;
  bool every_sample = false;
  int dir = +1;  // the contact starts on a pressing path
  double e_prev = 0, e_min = 0, peak_e = -1, peak_f = 0, kd = NAN, offset = 0;
  int sign = 0;
  bool first = true;

  // Returns whether this sample starts a pressing path.
  bool step(double e) {
    bool start = false;
    if (first) {
      first = false;
      e_prev = e;
      return false;
    }
    const double de = e - e_prev;
    if (de < 0 && dir > 0) {  // path end: sample k_d at the deepest point
      dir = -1;
      kd = peak_f / peak_e;
      sign = 0;
      e_min = e;
    } else if (de > 0 && dir < 0) {
      dir = +1;
      start = true;
      peak_e = -1;
      if (!std::isnan(kd)) {
        sign = kd <= kde ? 1 : -1;
        const double rise = every_sample ? e - e_min : de;
        offset = std::clamp(offset + sign * rise * (kp - kv), 0.0, max_offset);
      }
    } else if (dir > 0 && every_sample && sign != 0) {
      offset = std::clamp(offset + sign * de * (kp - kv), 0.0, max_offset);
    }
    if (dir < 0) e_min = std::min(e_min, e);
    e_prev = e;
    return start;
  }
  void record(double e, double f) {
    if (dir > 0 && e > peak_e) {
      peak_e = e;
      peak_f = f;
    }
  }
};

}  // namespace

TEST_CASE("sfa defaults derive from the device: k_p = 2 b_m/T, k_v = 0.8 k_p", "[sfa]") {
  DeviceInfo dev = test::phantom_like();
  SfaParameters p = parameters(nlohmann::json::object(), dev);
  CHECK(p.kp_N_per_m == Approx(1000.0));
  CHECK(p.kv_N_per_m == Approx(800.0));
  CHECK(p.path_hysteresis_m == Approx(0.03e-3));
  CHECK(p.max_offset_N == Approx(8.5));
  CHECK(p.offset_update == OffsetUpdate::first_sample);

  dev.damping_N_s_per_m = 2.0;  // another device: 2 kHz, b_m = 2, one sample of delay
  dev.rate_hz = 2000.0;
  dev.delay_samples = 1;
  p = parameters(nlohmann::json::object(), dev);
  CHECK(p.kp_N_per_m == Approx(2.0 * 2.0 / (0.5e-3 * 3.0)));
  CHECK(p.kv_N_per_m == Approx(0.8 * p.kp_N_per_m));

  p = parameters({{"kp", "2 N/mm"}, {"kv", "1.5 N/mm"}, {"offset_update", "every_sample"},
                  {"path_hysteresis", "0.06 mm"}, {"max_offset", "3 N"}},
                 dev);
  CHECK(p.kp_N_per_m == Approx(2000.0));
  CHECK(p.kv_N_per_m == Approx(1500.0));
  CHECK(p.offset_update == OffsetUpdate::every_sample);
  CHECK(p.path_hysteresis_m == Approx(0.06e-3));
  CHECK(p.max_offset_N == Approx(3.0));
}

TEST_CASE("sfa refuses what it cannot derive or render", "[sfa]") {
  DeviceInfo dev = test::phantom_like();
  dev.damping_N_s_per_m = NAN;
  CHECK_THROWS_WITH(parameters(nlohmann::json::object(), dev),
                    Catch::Contains("test.json: stabilizer.kp") && Catch::Contains("damping"));
  // With k_p given, nothing needs b_m.
  CHECK(parameters({{"kp", "1 N/mm"}}, dev).kv_N_per_m == Approx(800.0));
  dev = test::phantom_like();
  CHECK_THROWS_WITH(parameters({{"kv", "1.2 N/mm"}}, dev),
                    Catch::Contains("stabilizer.kv") && Catch::Contains("below kp"));
  CHECK_THROWS_WITH(parameters({{"offset_update", "sometimes"}}, dev),
                    Catch::Contains("offset_update") && Catch::Contains("every_sample"));
  CHECK_THROWS_WITH(parameters({{"kv", "0.8 N"}}, dev), Catch::Contains("stabilizer.kv"));
  // The energy_budget law needs b_m for its tank (k_p given, so only it does).
  dev.damping_N_s_per_m = NAN;
  CHECK_NOTHROW(parameters({{"kp", "1 N/mm"}}, dev));
  CHECK_THROWS_WITH(parameters({{"kp", "1 N/mm"}, {"offset_update", "energy_budget"}}, dev),
                    Catch::Contains("stabilizer.offset_update") && Catch::Contains("physical damping") &&
                        Catch::Contains("or another offset_update"));
  dev = test::phantom_like();
  CHECK_THROWS_WITH(parameters({{"tank_capacity", "-1 mJ"}}, dev), Catch::Contains("stabilizer.tank_capacity"));
}

TEST_CASE("sfa loads by name and is configured from a section with unit strings", "[sfa]") {
  const DeviceInfo dev = test::phantom_like();
  auto s = test::load_stabilizer("sfa", {{"kv", "0.5 N/mm"}, {"kp", "1 N/mm"}}, dev);
  ScriptedWall wall({10000.0, 0.0, 0.0});
  // First pressing path from free space: k_v*e, no offset yet.
  CHECK(s->compute(wall.tick(1e-3)).y() == Approx(0.5));
  CHECK(s->compute(wall.tick(2e-3)).y() == Approx(1.0));
  CHECK(test::signal(*s, "offset_N") == 0.0);
  CHECK(test::signal(*s, "phase") == static_cast<double>(SfaPhase::pressing));
}

TEST_CASE("sfa's offset changes only at pressing-path starts, by exactly alpha", "[sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m;
  const SfaParameters p = parameters(nlohmann::json::object(), dev);
  SfaStabilizer s(p);
  const double kde = 10000.0;
  ScriptedWall wall({kde, 0.0, 0.0});
  Oracle o{p.kp_N_per_m, p.kv_N_per_m, kde, p.max_offset_N};
  int starts = 0, updates = 0;
  double previous_offset = 0.0;
  for (int n = 0; n < 3000; ++n) {
    const double e = wobble(n, q);
    const bool start = o.step(e);
    const double f = s.compute(wall.tick(e)).y();
    o.record(e, f);
    const double offset = test::signal(s, "offset_N");
    INFO("n = " << n << ", e = " << e);
    CHECK(offset == Approx(o.offset).margin(1e-12));
    CHECK(f == Approx(p.kv_N_per_m * e + offset).margin(1e-12));  // eq. (3)
    if (offset != previous_offset) {
      CHECK(start);
      ++updates;
      // alpha of eq. (5): one encoder count times (k_p - k_v) here.
      CHECK(std::abs(offset - previous_offset) == Approx(q * (p.kp_N_per_m - p.kv_N_per_m)));
    }
    starts += start ? 1 : 0;
    previous_offset = offset;
  }
  // 6 cycles: 6 path starts after the first path (minima at 0.375 s + k*0.5 s);
  // k_d stays below 10 N/mm, so each start adds +alpha = 1 count * 200 N/m.
  CHECK(starts == 6);
  CHECK(updates == 6);
  CHECK(previous_offset == Approx(6 * q * 200.0));
  CHECK(test::signal(s, "displayed_stiffness_N_per_m") < kde);
}

TEST_CASE("sfa every_sample gives the whole pressing path the slope k_p", "[sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m;
  const SfaParameters p = parameters({{"offset_update", "every_sample"}}, dev);
  SfaStabilizer s(p);
  const double kde = 10000.0;
  ScriptedWall wall({kde, 0.0, 0.0});
  Oracle o{p.kp_N_per_m, p.kv_N_per_m, kde, p.max_offset_N, true};
  double f_prev = 0, e_prev = 0;
  int steep = 0;
  for (int n = 0; n < 3000; ++n) {
    const double e = wobble(n, q);
    o.step(e);
    const double f = s.compute(wall.tick(e)).y();
    o.record(e, f);
    INFO("n = " << n);
    CHECK(test::signal(s, "offset_N") == Approx(o.offset).margin(1e-12));
    if (n > 600 && o.dir > 0 && o.sign > 0 && e > e_prev) {
      CHECK((f - f_prev) / (e - e_prev) == Approx(p.kp_N_per_m));
      ++steep;
    }
    f_prev = f;
    e_prev = e;
  }
  CHECK(steep > 50);
  // Each full pressing path rises from 1.50 to 2.49 mm (quantized): the offset
  // gains 0.99 mm * 200 N/m per path; the sixth path is cut at 1.98 mm.
  CHECK(test::signal(s, "offset_N") == Approx((5 * 0.99e-3 + 0.48e-3) * 200.0).margin(1e-9));
}

TEST_CASE("sfa lowers the offset when k_d exceeds k_de", "[sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const SfaParameters p = parameters({{"offset_update", "every_sample"}}, dev);
  SfaStabilizer s(p);
  ScriptedWall wall({900.0, 0.0, 0.0});  // k_de just above k_v: overshoots after two paths
  Oracle o{p.kp_N_per_m, p.kv_N_per_m, 900.0, p.max_offset_N, true};
  int lowered = 0;
  for (int n = 0; n < 3000; ++n) {
    const double e = wobble(n, dev.encoder_resolution_m);
    o.step(e);
    o.record(e, s.compute(wall.tick(e)).y());
    REQUIRE(test::signal(s, "offset_N") == Approx(o.offset).margin(1e-12));
    lowered += test::signal(s, "alpha_N") < 0.0 && o.sign < 0 ? 1 : 0;
  }
  CHECK(lowered > 0);
}

TEST_CASE("sfa drops the offset with the contact and jumps to zero on leaving", "[sfa]") {
  const DeviceInfo dev = test::phantom_like();
  SfaStabilizer s(parameters({{"offset_update", "every_sample"}}, dev));
  ScriptedWall wall({10000.0, 0.0, 0.0});
  for (int n = 0; n < 1000; ++n) s.compute(wall.tick(wobble(n, dev.encoder_resolution_m)));
  const double offset = test::signal(s, "offset_N");
  REQUIRE(offset > 0.1);
  // Out in one step: eq. (3) gives 0 outside, a jump of the whole offset.
  CHECK(s.compute(wall.tick(1e-3)).y() == Approx(800.0 * 1e-3 + offset));
  CHECK(s.compute(wall.tick(-0.1e-3, Eigen::Vector3d::Zero(), true)).y() == 0.0);
  CHECK(s.compute(wall.tick(-0.2e-3)).y() == 0.0);
  CHECK(test::signal(s, "contacts") == 0.0);
  // A new contact starts from free space: no offset.
  CHECK(s.compute(wall.tick(0.3e-3)).y() == Approx(800.0 * 0.3e-3));
}

TEST_CASE("sfa keeps one state per object and renders normals independently", "[sfa]") {
  const DeviceInfo dev = test::phantom_like();
  SfaStabilizer s(parameters({{"offset_update", "every_sample"}}, dev));
  DeviceState d;
  Contact c[2];
  c[0].object = 3; c[0].normal_world = {1, 0, 0}; c[0].material.stiffness_N_per_m = 5000;
  c[1].object = 7; c[1].normal_world = {0, 0, 1}; c[1].material.stiffness_N_per_m = 5000;
  TickInput in;
  in.device = &d;
  in.period_s = 1e-3;
  in.contacts = c;
  for (int n = 0; n < 1000; ++n) {
    c[0].depth_m = wobble(n, 3e-5);
    c[1].depth_m = 1e-3;  // held still: no paths, no offset
    const Eigen::Vector3d f = s.compute(in);
    CHECK(f.z() == Approx(0.8));
    CHECK(f.y() == 0.0);
  }
  REQUIRE(s.contact(3) != nullptr);
  REQUIRE(s.contact(7) != nullptr);
  CHECK(s.contact(3)->offset_N() > 0.1);
  CHECK(s.contact(7)->offset_N() == 0.0);
  CHECK(s.contact(7)->pressing_paths() == 1);
}

TEST_CASE("sfa energy_budget ramps the offset toward the one that displays k_de, as far as the tank pays",
          "[sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m, kde = 5000.0;
  // Press to 40 counts, back 10, press again and hold at 31, then leave at
  // one count per sample; the applied force is fed back as the device
  // would. Returns the energy the force gave the handle over the contact.
  struct Drive {
    double peak_f = 0, generated_J = 0;
    std::vector<double> hold_offsets;
  };
  const auto drive = [&](const SfaParameters& p) {
    SfaStabilizer s(p);
    ScriptedWall wall({kde, 0.0, 0.0});
    Drive d;
    Eigen::Vector3d applied = Eigen::Vector3d::Zero();
    double e_prev = 0.0;
    const auto tick = [&](double e) {
      d.generated_J += applied.y() * (e_prev - e);  // the floor's normal is +y
      applied = s.compute(wall.tick(e, applied));
      e_prev = e;
    };
    for (int n = 1; n <= 40; ++n) tick(n * q);
    d.peak_f = applied.y();
    for (int n = 1; n <= 10; ++n) tick((40 - n) * q);
    for (int n = 0; n < 400; ++n) {
      tick(31 * q);
      d.hold_offsets.push_back(test::signal(s, "offset_N"));
    }
    for (int n = 30; n >= -5; --n) tick(n * q);
    return d;
  };
  SECTION("a full tank: 20 N/s to the target, then no further") {
    const SfaParameters p = parameters({{"offset_update", "energy_budget"}, {"tank_capacity", "1 J"}}, dev);
    REQUIRE(p.energy_guard);
    REQUIRE(p.offset_step_N == Approx(0.02));
    REQUIRE(p.boundary_margin_m == Approx(3 * q));
    const Drive d = drive(p);
    const double target = std::min(d.peak_f * (1.0 - p.kv_N_per_m / kde), d.peak_f - p.kv_N_per_m * 3 * q);
    REQUIRE(target > 0.2);
    // One step per sample from the press start while the path presses (a
    // held handle stays on its pressing path), up to the target.
    REQUIRE(target < 0.02 * 400);
    for (std::size_t i = 0; i < d.hold_offsets.size(); ++i)
      CHECK(d.hold_offsets[i] == Approx(std::min(target, 0.02 * static_cast<double>(i + 1))).margin(1e-12));
    // The tank paid for the offset's exit.
    CHECK(d.generated_J > 0.1e-3);
    CHECK(d.generated_J <= 1.0);
  }
  SECTION("an empty tank: the contact gives back no more than it took") {
    const Drive d = drive(parameters({{"offset_update", "energy_budget"}, {"tank_capacity", "0 J"}}, dev));
    // Only the b_m dissipation credited on the way (tens of uJ) may be spent.
    CHECK(d.generated_J <= 50e-6);
    const Drive full = drive(parameters({{"offset_update", "energy_budget"}, {"tank_capacity", "1 J"}}, dev));
    CHECK(full.generated_J > 10 * std::max(d.generated_J, 1e-6));
  }
  SECTION("the literal law for comparison: one alpha per path start") {
    const SfaParameters p = parameters(nlohmann::json::object(), dev);
    const Drive d = drive(p);
    CHECK(d.hold_offsets.back() == Approx(q * (p.kp_N_per_m - p.kv_N_per_m)));
  }
}

TEST_CASE("sfa's compute does not allocate", "[sfa][alloc]") {
  const DeviceInfo dev = test::phantom_like();
  SfaStabilizer s(parameters(nlohmann::json::object(), dev));
  ScriptedWall wall({10000.0, 0.0, 0.0});
  s.compute(wall.tick(1e-4));
  test::AllocationScope scope;
  for (int n = 0; n < 2000; ++n) s.compute(wall.tick(n < 1900 ? wobble(n, 3e-5) : -1e-3));
  CHECK(scope.allocations() == 0);
}
