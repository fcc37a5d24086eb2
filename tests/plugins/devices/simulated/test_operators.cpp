// Operators: the constant push, the hand's scripted reference and coupling,
// prescribed motion, and the validation of the scene's operator section.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "haptic/errors.hpp"
#include "hand_operator.hpp"
#include "operator_factory.hpp"
#include "sim_helpers.hpp"

using namespace haptic::test::sim;
using haptic::DeviceState;
using haptic::plugins::simulated::HandOperator;
using haptic::plugins::simulated::make_operator;
using Eigen::Vector3d;

namespace {
nlohmann::json free_device() {
  return {{"model", "test"}, {"mass", 0.075}, {"damping", 0.5}, {"friction", 0.0}, {"max_force", 8.5}};
}
HandOperator& hand_of(SimulatedDevice& d) { return dynamic_cast<HandOperator&>(*d.operator_model()); }
}  // namespace

TEST_CASE("constant_push: the device falls as under a constant force", "[simulated][operator]") {
  auto section = free_device();
  section["initial_position"] = {"0 mm", "5 mm", "0 mm"};
  auto d = make_device(section, {{"type", "constant_push"}, {"force", {"0 N", "-1 N", "0 N"}}});
  for (int i = 0; i < 100; ++i) d->advance(1e-3);
  const double tau = 0.15, t = 0.1;
  CHECK(d->true_position().y() == Approx(0.005 - 1.0 / 0.5 * (t - tau * (1 - std::exp(-t / tau)))).epsilon(1e-12));
  CHECK(d->operator_force().y() == Approx(-1.0));
}

TEST_CASE("hand: the reference follows approach, press, hold, cycles, tap, release, drag",
          "[simulated][operator][hand]") {
  auto section = free_device();
  section["initial_position"] = {0.0, 0.01, 0.0};
  const nlohmann::json op = {
      {"type", "hand"},
      {"script",
       {{{"type", "approach"}, {"distance", "10 mm"}, {"speed", "20 mm/s"}},         // 0.5 s
        {{"type", "press"}, {"depth", "2 mm"}, {"speed", "4 mm/s"}},                 // 0.5 s
        {{"type", "hold"}, {"duration", "0.25 s"}},                                  // 0.25 s
        {{"type", "cycles"}, {"amplitude", "1 mm"}, {"frequency", "2 Hz"}, {"count", 1}},  // 0.5 s
        {{"type", "tap"}, {"depth", "3 mm"}, {"duration", "0.2 s"}},                 // 0.2 s
        {{"type", "release"}, {"distance", "4 mm"}, {"speed", "8 mm/s"}},            // 0.5 s
        {{"type", "drag"}, {"path", {{"10 mm", "0 mm", "0 mm"}, {"10 mm", "0 mm", "5 mm"}}},
         {"speed", "10 mm/s"}}}}};                                                   // 1.5 s
  auto d = make_device(section, op);
  auto& hand = hand_of(*d);
  const auto at = [&](double t) {
    while (d->time() < t - 1e-9) d->advance(1e-3);
    return hand.reference();
  };
  // References are evaluated mid-substep: allow 1/20 of a sample of travel.
  const double tol = 2e-5;
  CHECK(at(0.25).y() == Approx(0.005).margin(tol));
  CHECK(at(0.5).y() == Approx(0.0).margin(tol));
  CHECK(at(0.75).y() == Approx(-0.001).margin(tol));
  CHECK(at(1.1).y() == Approx(-0.002).margin(tol));
  CHECK(at(1.5).y() == Approx(-0.004).margin(tol));  // cycle peak: 2A deeper
  CHECK(at(1.85).y() == Approx(-0.005).margin(tol));  // tap: fully in at half its duration
  CHECK(at(2.2).y() == Approx(0.0).margin(tol));      // release: half of 4 mm up from -2 mm
  const Vector3d mid = at(2.95);                      // drag: 5 mm along the first leg
  CHECK(mid.x() == Approx(0.005).margin(tol));
  CHECK(mid.y() == Approx(0.002).margin(tol));
  const Vector3d corner = at(3.45);
  CHECK(corner.x() == Approx(0.01).margin(tol));
  CHECK(corner.z() == Approx(0.0).margin(tol));
  const Vector3d end = at(4.6);
  CHECK(end.x() == Approx(0.01).margin(tol));
  CHECK(end.z() == Approx(0.005).margin(tol));
  CHECK(hand.script().finished());
}

TEST_CASE("hand: a press to a force stops when the grip feels it, on a wall", "[simulated][operator][hand]") {
  auto section = load_profile("phantom_premium_1_5");
  section["initial_position"] = {0.0, 0.0, 0.0};
  const nlohmann::json op = {{"type", "hand"}, {"grip_damping", "3 N*s/m"},
                             {"script", {{{"type", "press"}, {"force", "1.5 N"}, {"speed", "10 mm/s"}},
                                         {{"type", "hold"}, {"duration", "5 s"}}}}};
  auto d = make_device(section, op);
  const auto r = run_wall(*d, 800.0, 2.0);
  auto& hand = hand_of(*d);
  CHECK(hand.script().segment() == 1);  // holding
  // At rest the wall carries what the hand pushes: within a few counts of 1.5 N.
  CHECK(r.force.back() == Approx(1.5).margin(0.1));
  CHECK(-d->operator_force().y() == Approx(1.5).margin(0.1));
}

TEST_CASE("hand: force cycles press to high, ease off to low, count times, in contact",
          "[simulated][operator][hand]") {
  auto section = load_profile("phantom_premium_1_5");
  section["initial_position"] = {0.0, 0.0, 0.0};
  section["friction"] = "0 N";
  const nlohmann::json op = {
      {"type", "hand"},
      {"grip_damping", "3 N*s/m"},
      {"script",
       {{{"type", "press"}, {"force", "1 N"}, {"speed", "10 mm/s"}},
        {{"type", "force_cycles"}, {"high", "1 N"}, {"low", "0.6 N"}, {"speed", "2 mm/s"}, {"count", 3}},
        {{"type", "hold"}, {"duration", "5 s"}}}}};
  auto d = make_device(section, op);
  auto& hand = hand_of(*d);
  // A soft 0.8 N/mm wall at y = 0; the reference turns where the grip feels
  // high or low, so the wall force there is within the hand's lag of them.
  const double k = 800.0, T = 1e-3;
  std::vector<double> turn_forces;
  double last_ref = 0.0, heading = 0.0;
  bool left_wall = false;
  DeviceState s;
  for (int i = 0; i < 10000; ++i) {
    d->read(s);
    const double e = -s.position_m.y();
    const double f = e > 0.0 ? k * e : 0.0;
    d->write(Vector3d(0.0, f, 0.0));
    d->advance(T);
    if (hand.script().segment() != 1) continue;
    left_wall = left_wall || e <= 0.0;
    const double ref = hand.reference().y();
    const double step = ref - last_ref;
    if (std::abs(step) > 1e-9) {
      const double h = step < 0.0 ? 1.0 : -1.0;  // +1 pressing (down)
      if (heading != 0.0 && h != heading) turn_forces.push_back(f);
      heading = h;
    }
    last_ref = ref;
  }
  CHECK(hand.script().segment() == 2);  // three cycles done, holding
  CHECK_FALSE(left_wall);
  // press -> ease, ease -> press, ..., the last ease-off ends the segment: 5 turns.
  REQUIRE(turn_forces.size() == 5);
  for (std::size_t i = 0; i < turn_forces.size(); ++i) {
    INFO("turn " << i << ": " << turn_forces[i] << " N");
    CHECK(turn_forces[i] == Approx(i % 2 == 0 ? 1.0 : 0.6).margin(0.1));
  }
}

TEST_CASE("hand: force cycles with nothing to press end at max_depth; a zero count ends at once",
          "[simulated][operator][hand]") {
  auto section = free_device();
  const nlohmann::json op = {
      {"type", "hand"},
      {"script",
       {{{"type", "force_cycles"}, {"high", "1 N"}, {"low", "0.5 N"}, {"speed", "10 mm/s"}, {"max_depth", "2 mm"},
         {"count", 3}},
        {{"type", "force_cycles"}, {"high", "1 N"}, {"low", "0.5 N"}, {"count", 0}},
        {{"type", "hold"}, {"duration", "5 s"}}}}};
  auto d = make_device(section, op);
  auto& hand = hand_of(*d);
  for (int i = 0; i < 150; ++i) d->advance(1e-3);
  CHECK(hand.script().segment() == 0);  // 1.5 mm of 2 mm: still pressing the air
  for (int i = 0; i < 100; ++i) d->advance(1e-3);
  CHECK(hand.script().segment() == 2);  // ended at 2 mm, and the zero-count segment at once
  CHECK(hand.reference().y() == Approx(-0.002).margin(1e-5));
}

TEST_CASE("hand: rigid coupling adds the hand's mass and damping", "[simulated][operator][hand]") {
  auto section = free_device();
  section["initial_velocity"] = {0.0, 0.1, 0.0};
  const nlohmann::json op = {{"type", "hand"}, {"coupling", "rigid"}, {"mass", "0.425 kg"},
                             {"damping", "2 N*s/m"}, {"stiffness", "0 N/m"}};
  auto d = make_device(section, op);
  for (int i = 0; i < 200; ++i) d->advance(1e-3);
  const double m = 0.5, b = 2.5, tau = m / b;
  CHECK(d->true_position().y() == Approx(0.1 * tau * (1 - std::exp(-0.2 / tau))).epsilon(1e-12));
  CHECK(d->energy().kinetic_J == Approx(0.5 * m * std::pow(0.1 * std::exp(-0.2 / tau), 2)).epsilon(1e-9));
}

TEST_CASE("hand: a grip spring oscillates at the two-mass frequency", "[simulated][operator][hand]") {
  // Hand body (no arm spring or damping) and handle joined by k_g: the relative
  // motion rings at sqrt(k_g (1/m + 1/m_h)).
  auto section = free_device();
  section["damping"] = 0.0;
  section["initial_velocity"] = {0.0, 0.05, 0.0};
  const nlohmann::json op = {{"type", "hand"}, {"mass", "0.3 kg"}, {"damping", 0}, {"stiffness", 0},
                             {"grip_stiffness", "500 N/m"}, {"grip_damping", 0}};
  const double w = std::sqrt(500.0 * (1 / 0.075 + 1 / 0.3));
  // v_handle(t) = v_cm + (v0 - v_cm) cos(w t): back to v0 after one period.
  const double period = 2 * std::numbers::pi / w;
  const auto ticks = static_cast<int>(std::round(period / 1e-4));
  auto fine = section;
  fine["rate"] = "10 kHz";
  auto e = make_device(fine, op);
  for (int i = 0; i < ticks / 2; ++i) e->advance(1e-4);
  CHECK(e->true_velocity().y() == Approx(0.01 - 0.04).margin(0.05 * 0.02));
  for (int i = ticks / 2; i < ticks; ++i) e->advance(1e-4);
  // Centre-of-mass velocity is 0.05 * 0.075 / 0.375 = 0.01 m/s; after one period the handle is back at 0.05.
  CHECK(e->true_velocity().y() == Approx(0.05).margin(0.05 * 0.02));
}

TEST_CASE("operator: the section is validated with paths in messages", "[simulated][operator][errors]") {
  const std::string w = "scene.json: operator";
  const Vector3d start = Vector3d::Zero();
  const auto fails = [&](const nlohmann::json& j) {
    try {
      make_operator(&j, w, start, 1);
    } catch (const haptic::SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(fails({{"type", "constant_push"}, {"force", {"0 N", "-1 mm", "0 N"}}}),
             Catch::Contains("scene.json: operator.force.1"));
  CHECK_THAT(fails({{"type", "constant_push"}, {"force", {0, -1, 0}}, {"forse", 1}}),
             Catch::Contains("operator.forse: unknown key") && Catch::Contains("force"));
  CHECK_THAT(fails({{"type", "constant_push"}}), Catch::Contains("operator.force: required"));
  CHECK_THAT(fails({{"type", "elbow"}}), Catch::Contains("operator.type: unknown operator type \"elbow\""));
  CHECK_THAT(fails({{"force", {0, 0, 0}}}), Catch::Contains("operator.type"));
  CHECK_THAT(fails({{"type", "hand"}, {"mass", "3 N"}}), Catch::Contains("operator.mass"));
  CHECK_THAT(fails({{"type", "hand"}, {"coupling", "glue"}}), Catch::Contains("operator.coupling") &&
                                                                  Catch::Contains("grip, rigid"));
  CHECK_THAT(fails({{"type", "hand"}, {"script", {{{"type", "hold"}}}}}),
             Catch::Contains("operator.script.0.duration: required"));
  CHECK_THAT(fails({{"type", "hand"}, {"script", {{{"type", "hold"}, {"duration", "1 s"}}, {{"type", "jump"}}}}}),
             Catch::Contains("operator.script.1.type: unknown segment type \"jump\""));
  CHECK_THAT(fails({{"type", "hand"}, {"script", {{{"type", "press"}, {"depth", "1 mm"}, {"force", "1 N"}}}}}),
             Catch::Contains("operator.script.0: give exactly one of depth, force"));
  CHECK_THAT(fails({{"type", "hand"}, {"script", {{{"type", "drag"}, {"path", {{"1 mm", "2 s", "0 m"}}}}}}}),
             Catch::Contains("operator.script.0.path.0.1"));
  CHECK_THAT(fails({{"type", "hand"}, {"script", {{{"type", "tap"}, {"depth", "1 mm"}, {"direction", {0, 0, 0}}}}}}),
             Catch::Contains("operator.script.0.direction: a direction must not be zero"));
  CHECK_THAT(fails({{"type", "hand"}, {"script", {{{"type", "force_cycles"}, {"high", "1 N"}, {"low", "1 N"}}}}}),
             Catch::Contains("operator.script.0.low: must be below high"));
  CHECK_THAT(fails({{"type", "hand"}, {"script", {{{"type", "force_cycles"}, {"high", "1 N"}}}}}),
             Catch::Contains("operator.script.0.low: required"));
  CHECK(fails({{"type", "none"}}) == "no error");
  CHECK(fails(nullptr) == "no error");
}

TEST_CASE("hand script: the reference asked for again at the same time follows a segment's end",
          "[simulated][operator][hand]") {
  // A hand asks for the reference at one time several times a sample; a
  // press that ends in between must give the hold's reference, not the press's.
  using haptic::plugins::simulated::HandScript;
  using haptic::plugins::simulated::ScriptSegment;
  ScriptSegment press;
  press.kind = ScriptSegment::Kind::press_force;
  press.speed_m_per_s = 0.01;
  press.depth_m = 0.005;
  press.force_N = 1.0;
  ScriptSegment hold;
  hold.kind = ScriptSegment::Kind::hold;
  hold.duration_s = 1.0;
  HandScript script({press, hold}, {});
  script.reset(Vector3d(0.0, 0.01, 0.0));
  Vector3d x, v;
  script.evaluate(0.1, x, v);
  CHECK(x.y() == Approx(0.009));
  CHECK(v.y() == Approx(-0.01));
  script.sense(0.1, Vector3d(0.0, -0.5, 0.0));  // below the press's force: presses on
  script.evaluate(0.1, x, v);
  CHECK(v.y() == Approx(-0.01));
  script.sense(0.1, Vector3d(0.0, -2.0, 0.0));  // felt: the hold starts here
  CHECK(script.segment() == 1);
  script.evaluate(0.1, x, v);
  CHECK(x.y() == Approx(0.009));
  CHECK(v.y() == 0.0);
  script.evaluate(0.2, x, v);
  CHECK(x.y() == Approx(0.009));
  // And a reset starts over, whatever was asked before.
  script.reset(Vector3d(0.0, 0.02, 0.0));
  script.evaluate(0.2, x, v);
  CHECK(x.y() == Approx(0.018));
  CHECK(script.segment() == 0);
}
