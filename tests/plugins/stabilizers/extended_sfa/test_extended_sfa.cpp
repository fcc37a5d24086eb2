// Plugin "extended_sfa" against seed §VI: k_de on the first pressing path,
// the switch to SFA without a force jump, and the release that reaches zero
// at the shifted boundary of eq. (7).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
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
      validate_config(section, extended_sfa_keys().data(), extended_sfa_keys().size(), "test.json: stabilizer", "plugin \"extended_sfa\"");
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

TEST_CASE("extended_sfa's energy guard names what it needs from the device", "[extended_sfa]") {
  DeviceInfo dev = test::phantom_like();
  dev.damping_N_s_per_m = NAN;
  CHECK_THROWS_WITH(parameters({{"kp", "1 N/mm"}}, dev),
                    Catch::Contains("test.json: stabilizer.energy_guard") && Catch::Contains("physical damping") &&
                        Catch::Contains("energy_guard: false"));
  CHECK_NOTHROW(parameters({{"kp", "1 N/mm"}, {"energy_guard", false}}, dev));
  dev = test::phantom_like();
  dev.continuous_force_N = 0.0;
  dev.max_force_N = 0.0;
  CHECK_THROWS_WITH(parameters(nlohmann::json::object(), dev),
                    Catch::Contains("stabilizer.tank_capacity") && Catch::Contains("continuous or peak force"));
  CHECK(parameters({{"tank_capacity", "2 mJ"}}, dev).tank.capacity_J == Approx(2e-3));
  // The default: F_cont^2/(2 k_v) = 1.4^2/1600 J on the Phantom profile.
  CHECK(parameters(nlohmann::json::object(), test::phantom_like()).tank.capacity_J == Approx(1.4 * 1.4 / 1600.0));
}

TEST_CASE("extended_sfa switches to SFA without a jump and releases to zero at the shifted boundary",
          "[extended_sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m, kde = 5000.0;
  // The seed's release, unguarded (the guard is tested below).
  const SfaParameters p = parameters({{"energy_guard", false}}, dev);
  REQUIRE(p.first_path_end_m == Approx(2 * q));
  const double kv = p.kv_N_per_m;
  SfaStabilizer s(p);
  ScriptedWall wall({kde, 0.0, 0.0});
  // Press to e_p = 1.2 mm.
  double e = 0.0;
  for (int n = 1; n <= 40; ++n) s.compute(wall.tick(e = n * q));
  const double e_p = e;
  CHECK(test::signal(s, "force_N") == Approx(kde * e_p));
  // Release at 30 mm/s (one count per sample) out through the boundary. The
  // first count back is still the first path (k_de line); the second ends
  // it, and the releasing line passes through that point (e_i, k_de e_i).
  const double e_i = e_p - 2 * q, f_i = kde * e_i;
  const double boundary = (kv * e_i - f_i) / kv;  // eq. (7), in penetration coordinates
  REQUIRE(boundary < 0.0);
  double f_prev = kde * e_p;
  bool ended = false;
  for (int n = 1; n < 400 && !ended; ++n) {
    e = e_p - n * q;
    const double f = s.compute(wall.tick(e)).y();
    INFO("e = " << e);
    if (n == 1) {
      CHECK(f == Approx(kde * e));
      CHECK(test::signal(s, "phase") == static_cast<double>(SfaPhase::first_press));
    } else {
      // The line through (e_i, f_i) with slope k_v, inside the boundary and
      // beyond it (no contact reported there).
      CHECK(f == Approx(std::max(0.0, f_i + kv * (e - e_i))).margin(1e-12));
    }
    // No jump: at most one count of the first path's slope k_de.
    CHECK(f_prev - f <= kde * q * (1 + 1e-9));
    if (n == 2) {
      CHECK(test::signal(s, "phase") == static_cast<double>(SfaPhase::releasing));
      CHECK(test::signal(s, "offset_N") == Approx(f_i - kv * e_i));
      CHECK(test::signal(s, "shifted_boundary_m") == Approx(boundary));
      CHECK(test::signal(s, "boundary_shift_m") == Approx(-boundary));
      CHECK(test::signal(s, "displayed_stiffness_N_per_m") == Approx(kde));
    }
    if (n > 2) CHECK(f_prev - f <= kv * q * (1 + 1e-9));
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
  const SfaParameters p = parameters({{"energy_guard", false}}, dev);
  SfaStabilizer s(p);
  ScriptedWall wall({kde, 0.0, 0.0});
  for (int n = 1; n <= 40; ++n) s.compute(wall.tick(n * q));      // press to 1.2 mm
  for (int n = 1; n <= 10; ++n) s.compute(wall.tick((40 - n) * q));  // release to 0.9 mm
  // The first path ended two counts back, at 38 counts.
  const double offset = test::signal(s, "offset_N");
  CHECK(offset == Approx((kde - p.kv_N_per_m) * 38 * q));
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

TEST_CASE("extended_sfa's first path survives a one-count impact rebound and ends on a release or a held press",
          "[extended_sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m, kde = 5000.0;
  const SfaParameters p = parameters({{"energy_guard", false}}, dev);
  REQUIRE(p.first_path_hold_samples == 20);
  const auto phase = [](const SfaStabilizer& s) { return static_cast<SfaPhase>(test::signal(s, "phase")); };
  SECTION("a one-count rebound at impact does not end it") {
    SfaStabilizer s(p);
    ScriptedWall wall({kde, 0.0, 0.0});
    for (int n = 1; n <= 10; ++n) s.compute(wall.tick(n * q));
    // Bounces back one count for 3 samples (as a fast impact does), then
    // presses on: still the first path, still k_de.
    for (int n = 0; n < 3; ++n) {
      CHECK(s.compute(wall.tick(9 * q)).y() == Approx(kde * 9 * q));
      CHECK(phase(s) == SfaPhase::first_press);
    }
    for (int n = 10; n <= 30; ++n) CHECK(s.compute(wall.tick(n * q)).y() == Approx(kde * n * q));
    CHECK(phase(s) == SfaPhase::first_press);
    CHECK(test::signal(s, "pressing_paths") == 1.0);
    CHECK(test::signal(s, "offset_N") == 0.0);
  }
  SECTION("a 3-count release ends it at the second count") {
    SfaStabilizer s(p);
    ScriptedWall wall({kde, 0.0, 0.0});
    for (int n = 1; n <= 30; ++n) s.compute(wall.tick(n * q));
    s.compute(wall.tick(29 * q));
    CHECK(phase(s) == SfaPhase::first_press);
    s.compute(wall.tick(28 * q));
    CHECK(phase(s) == SfaPhase::releasing);
    CHECK(test::signal(s, "displayed_stiffness_N_per_m") == Approx(kde));
    const double f = s.compute(wall.tick(27 * q)).y();
    CHECK(f == Approx(kde * 28 * q - p.kv_N_per_m * q));
  }
  SECTION("a held press dithering by one count ends it after first_path_hold") {
    SfaStabilizer s(p);
    ScriptedWall wall({kde, 0.0, 0.0});
    for (int n = 1; n <= 30; ++n) s.compute(wall.tick(n * q));
    int ended_after = -1;
    for (int n = 1; n <= 40 && ended_after < 0; ++n) {
      s.compute(wall.tick((n % 2 == 0 ? 30 : 29) * q));
      if (phase(s) != SfaPhase::first_press) ended_after = n;
    }
    // No new deepest sample after the 30th count: 20 samples later, on a
    // sample one count back.
    CHECK(ended_after >= 19);
    CHECK(ended_after <= 21);
    CHECK(test::signal(s, "offset_N") == Approx((kde - p.kv_N_per_m) * 29 * q));
  }
}

namespace {
// Press at one count per sample to `counts`, then release at the same speed
// far out, with the applied force fed back as the device would. Returns the
// energy the force gave the handle (> 0 = generated) and the largest force
// step between samples.
struct Cycle {
  double generated_J = 0, largest_step_N = 0, tank_J = 0;
  std::vector<double> e, f;
};
Cycle press_and_release(const SfaParameters& p, double kde, int counts, double q) {
  SfaStabilizer s(p);
  ScriptedWall wall({kde, 0.0, 0.0});
  Cycle c;
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  double e_prev = 0.0;
  for (int n = 1; n <= 2 * counts + 400; ++n) {
    const double e = (n <= counts ? n : 2 * counts - n) * q;
    c.generated_J += applied.y() * (e_prev - e);  // the floor's normal is +y: the handle moves by -de
    const Eigen::Vector3d f = s.compute(wall.tick(e, applied));
    if (!c.f.empty()) c.largest_step_N = std::max(c.largest_step_N, std::abs(f.y() - c.f.back()));
    c.e.push_back(e);
    c.f.push_back(f.y());
    applied = f;
    e_prev = e;
  }
  c.tank_J = test::signal(s, "energy_tank_J");
  return c;
}
}  // namespace

TEST_CASE("extended_sfa's energy guard pays the seed's release from its tank and no more", "[extended_sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m, kde = 5000.0;
  const int counts = 40;
  // The active energy of the seed's first cycle (eq. 7): press along k_de to
  // e_i, release along k_v from there to the shifted boundary,
  // 1/2 f_i^2 (1/k_v - 1/k_de), with e_i two counts back from the deepest.
  const SfaParameters literal = parameters({{"energy_guard", false}}, dev);
  const double kv = literal.kv_N_per_m;
  const Cycle seed = press_and_release(literal, kde, counts, q);
  const double f_i = kde * (counts - 2) * q;
  const double active = 0.5 * f_i * f_i * (1.0 / kv - 1.0 / kde);
  CHECK(seed.generated_J == Approx(active).epsilon(0.05));

  SECTION("a tank that covers it leaves the seed's release as it is") {
    const Cycle c = press_and_release(parameters({{"tank_capacity", std::to_string(1.2 * active) + " J"}}, dev),
                                      kde, counts, q);
    REQUIRE(c.f.size() == seed.f.size());
    for (std::size_t i = 0; i < c.f.size(); ++i) CHECK(c.f[i] == Approx(seed.f[i]).margin(1e-12));
    // What is left: the capacity less what the cycle generated, plus the
    // little b_m dissipation credited on the way out.
    CHECK(c.tank_J >= 1.2 * active - c.generated_J - 1e-12);
    CHECK(c.tank_J <= 1.2 * active - c.generated_J + 0.01 * active);
  }
  SECTION("half a tank: the release bends down, gives half, and never steps") {
    const Cycle c =
        press_and_release(parameters({{"tank_capacity", std::to_string(0.5 * active) + " J"}}, dev), kde, counts, q);
    // At constant speed the prediction is exact; the tank also holds the
    // b_m dissipation credited during the contact (under 1 %).
    CHECK(c.generated_J <= 0.51 * active);
    CHECK(c.generated_J >= 0.45 * active);
    CHECK(c.largest_step_N <= kde * q * (1 + 1e-9));
    CHECK(c.tank_J == Approx(0.0).margin(0.01 * active));
  }
  SECTION("an empty tank: the release gives back no more than the press took") {
    const Cycle c = press_and_release(parameters({{"tank_capacity", "0 J"}}, dev), kde, counts, q);
    CHECK(c.generated_J <= 0.001 * active);  // the credited b_m dissipation
    // The sampled k_de line itself gives back k_de*q/2 per count more than it
    // took, so the release must come down faster than it: in steps of up to
    // two counts of k_de.
    CHECK(c.largest_step_N <= 2.1 * kde * q);
    // The rendered force never rises above the first path's k_de line.
    for (std::size_t i = 0; i < c.f.size(); ++i) CHECK(c.f[i] <= kde * std::max(0.0, c.e[i]) + 1e-9);
  }
}

TEST_CASE("extended_sfa's contacts held at once share the tank instead of each spending it", "[extended_sfa]") {
  // Two objects pressed together along the same normal (a handle in a
  // corner of two coincident walls), the same press and release as above.
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m, kde = 5000.0;
  const int counts = 40;
  const auto generated = [&](const nlohmann::json& section, int objects) {
    SfaStabilizer s(parameters(section, dev));
    DeviceState state;
    std::array<Contact, 2> contacts{};
    TickInput in;
    in.period_s = 1e-3;
    in.device = &state;
    Eigen::Vector3d applied = Eigen::Vector3d::Zero();
    double e_prev = 0.0, out = 0.0;
    for (int n = 1; n <= 2 * counts + 400; ++n) {
      const double e = (n <= counts ? n : 2 * counts - n) * q;
      out += applied.y() * (e_prev - e);
      state.velocity_m_per_s = Eigen::Vector3d(0.0, -(e - e_prev) / 1e-3, 0.0);
      state.position_m = Eigen::Vector3d(0.0, -e, 0.0);
      for (int k = 0; k < 2; ++k) {
        contacts[k].object = k;
        contacts[k].depth_m = e;
        contacts[k].material = Material{kde, 0.0, 0.0};
      }
      in.time_s = n * 1e-3;
      in.previous_force_N = applied;
      in.contacts = e > 0.0 ? std::span<const Contact>(contacts.data(), objects) : std::span<const Contact>();
      applied = s.compute(in);
      e_prev = e;
    }
    return out;
  };
  const double one_unguarded = generated({{"energy_guard", false}}, 1);
  const double capacity = 0.4 * one_unguarded;
  const nlohmann::json guarded = {{"tank_capacity", std::to_string(capacity) + " J"}};
  const double one = generated(guarded, 1), two = generated(guarded, 2);
  INFO("unguarded " << one_unguarded << " J, guarded: one contact " << one << " J, two " << two << " J");
  CHECK(one <= 1.05 * capacity);  // the b_m credit on the way out is under 5 %
  CHECK(one >= 0.9 * capacity);
  // Two contacts together spend the one tank, not one each.
  CHECK(two <= 1.05 * capacity);
  CHECK(generated({{"energy_guard", false}}, 2) > 1.9 * one_unguarded);
}

TEST_CASE("extended_sfa gives k_de to a contact from free space, k_v to a bounce (rebound = plain_sfa)",
          "[extended_sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m;
  const SfaParameters p = parameters({{"free_space_time", "50 ms"}, {"rebound", "plain_sfa"}}, dev);
  REQUIRE_FALSE(p.resume_bounce);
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

namespace {
// Press at one count per sample to `counts`, release at the same speed until
// `out` counts past where the force reached zero, stay there `away`
// samples and press back in to `back` counts, with the applied force fed
// back as the device would. Returns the force and offset of every sample of
// the return.
struct Return {
  std::vector<double> e, f, offset;
  double left_with_N = 0.0;  // offset at the last sample with a force on the way out
  double generated_J = 0.0;  // energy the force gave the handle over the whole run
};
Return bounce(const SfaParameters& p, double kde, int counts, int out, int away, int back, double q) {
  SfaStabilizer s(p);
  test::FedBackWall wall(s, {kde, 0.0, 0.0});
  Return r;
  const auto tick = [&](double e) { return wall.tick(e); };
  for (int n = 1; n <= counts; ++n) tick(n * q);
  int n = counts - 1, zero = 0;
  for (; zero < out; --n) {
    const double offset = test::signal(s, "offset_N");  // before this tick
    if (tick(n * q) <= 0.0 && n < 0 && zero++ == 0) r.left_with_N = offset;
  }
  const int far = n + 1;
  for (int k = 0; k < away; ++k) tick(far * q);
  for (int k = far + 1; k <= back; ++k) {
    r.e.push_back(k * q);
    r.f.push_back(tick(k * q));
    r.offset.push_back(test::signal(s, "offset_N"));
  }
  r.generated_J = wall.generated_J();
  return r;
}
}  // namespace

TEST_CASE("extended_sfa with rebound = resume: a bounce comes back on the releasing line it left on",
          "[extended_sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m, kde = 5000.0;
  REQUIRE(parameters(nlohmann::json::object(), dev).resume_bounce);  // the default
  const SfaParameters p = parameters({{"energy_guard", false}, {"rebound", "resume"}}, dev);
  const double kv = p.kv_N_per_m, alpha = q * (p.kp_N_per_m - kv);
  // Press to 40 counts and leave: the first path ends two counts back, at
  // f_i = k_de 38 q, and the line k_v e + dO reaches zero at e~ = -dO/k_v.
  const double d_o = (kde - kv) * 38 * q;
  const int out = 10;  // 10 counts past e~: a flight of 50 ms, within free_space_time
  const Return r = bounce(p, kde, 40, out, 30, 20, q);
  CHECK(r.left_with_N == Approx(d_o));
  bool pushing = false;
  for (std::size_t i = 0; i < r.e.size(); ++i) {
    INFO("e = " << r.e[i]);
    // The same line, raised by at most the one alpha of eq. (4) at the
    // start of this pressing path (k_d of the last path was k_de).
    CHECK(r.f[i] >= std::max(0.0, kv * r.e[i] + d_o) - 1e-12);
    CHECK(r.f[i] <= std::max(0.0, kv * r.e[i] + d_o) + alpha + 1e-12);
    if (i > 0) CHECK(r.f[i] - r.f[i - 1] <= kv * q + alpha + 1e-12);  // no step into the wall or at e = 0
    pushing = pushing || r.f[i] > 0.0;
    if (r.f[i] > 0.0) CHECK(r.offset[i] >= d_o - 1e-12);
  }
  CHECK(pushing);
  CHECK(r.f.back() == Approx(kv * 20 * q + d_o).margin(alpha + 1e-12));
  // With rebound = plain_sfa the same return starts at the original boundary
  // with no offset (the flight back there takes about 0.25 s: a bounce if
  // free_space_time is longer).
  const Return plain = bounce(
      parameters({{"energy_guard", false}, {"rebound", "plain_sfa"}, {"free_space_time", "0.5 s"}}, dev), kde, 40,
      out, 30, 20, q);
  for (std::size_t i = 0; i < plain.e.size(); ++i) CHECK(plain.f[i] == Approx(std::max(0.0, kv * plain.e[i])));
}

TEST_CASE("rebound = resume under the energy guard: an empty tank keeps the line it came back on, not a raise",
          "[extended_sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m, kde = 5000.0;
  // A tank that pays the seed's first cycle and little more: G at 38 counts
  // is 1/2 f_i^2 (1/k_v - 1/k_de) = 1.36 mJ; after it the tank is nearly
  // empty (or in debt from the sampled k_de line), so the margin on the way
  // back is the energy the return itself absorbs.
  const SfaParameters p = parameters({{"tank_capacity", "1.4 mJ"}, {"rebound", "resume"}}, dev);
  const double kv = p.kv_N_per_m, alpha = q * (p.kp_N_per_m - kv);
  const Return r = bounce(p, kde, 40, 10, 30, 20, q);
  REQUIRE(r.left_with_N > 0.0);
  double resumed = -1.0;
  for (std::size_t i = 0; i < r.e.size(); ++i) {
    if (r.f[i] <= 0.0) continue;
    INFO("e = " << r.e[i]);
    if (resumed < 0.0) {
      resumed = r.offset[i];
      // It came back with the offset it left with (less the bend of the
      // guard's last sample out, at most one count of k_de).
      CHECK(resumed >= r.left_with_N - kde * q - 1e-12);
      CHECK(r.e[i] < 0.0);  // on the releasing line, outside the original boundary
    }
    // The guard never cuts below the offset it came back with, and what
    // eq. (4) raises above it is at most alpha.
    CHECK(r.offset[i] >= resumed - 1e-12);
    CHECK(r.offset[i] <= resumed + alpha + 1e-12);
  }
  CHECK(resumed > 0.0);
  // The return on the kept line generates nothing beyond the first cycle's
  // tank and the k_v line's own sampled surplus: k_v q / 2 per count of the
  // release at one count per sample (k_v < k_p, b_m dissipates it).
  const double release_counts = 40 + r.left_with_N / kv / q;
  CHECK(r.generated_J <= 1.4e-3 + 0.5 * kv * q * q * release_counts + 1e-9);
}

TEST_CASE("rebound = resume: a flight longer than free_space_time is a new touch from free space",
          "[extended_sfa]") {
  const DeviceInfo dev = test::phantom_like();
  const double q = dev.encoder_resolution_m, kde = 5000.0;
  const SfaParameters p = parameters({{"energy_guard", false}, {"rebound", "resume"}, {"free_space_time", "50 ms"}}, dev);
  const Return r = bounce(p, kde, 40, 10, 80, 2, q);  // 100 ms away
  // Back at the original boundary on the k_de line of a new first path.
  for (std::size_t i = 0; i < r.e.size(); ++i) CHECK(r.f[i] == Approx(r.e[i] > 0.0 ? kde * r.e[i] : 0.0));
}

TEST_CASE("extended_sfa's compute does not allocate", "[extended_sfa][alloc]") {
  const DeviceInfo dev = test::phantom_like();
  SfaStabilizer s(parameters(nlohmann::json::object(), dev));
  ScriptedWall wall({5000.0, 0.0, 0.0});
  s.compute(wall.tick(1e-4));
  test::AllocationScope scope;
  for (int n = 0; n < 300; ++n) s.compute(wall.tick(test::quantize(1e-3 * std::sin(n * 0.02), 3e-5)));
  // Bounces that leave past the shifted boundary and resume on the line.
  int resumed = 0;
  bool was_out = false;
  for (int n = 0; n < 600; ++n) {
    const double e = test::quantize(4e-3 * std::sin(n * 0.1) - 2e-3, 3e-5);
    const double f = s.compute(wall.tick(e)).y();
    resumed += was_out && e < 0.0 && f > 0.0 ? 1 : 0;
    was_out = f == 0.0;
  }
  CHECK(scope.allocations() == 0);
  CHECK(resumed > 0);
}
