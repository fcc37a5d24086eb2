// The operator population (docs/operators.md, "Populations"): hands drawn
// deterministically from a seed, inside their ranges, with the script's
// numbers following the draws; and the draw reaching a built device through
// its Simulation.
#include <catch2/catch.hpp>

#include "haptic/errors.hpp"
#include "haptic/scene.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/simulation.hpp"
#include "operator_population.hpp"
#include "test_paths.hpp"

using namespace haptic::plugins::simulated;
using haptic::PopulationDraw;
using haptic::PopulationRequest;

TEST_CASE("population: samples are drawn deterministically from the seed, inside their ranges", "[population]") {
  const auto scene = haptic::load_scene(haptic::test::scene_path("paper/flat_surface.json"));
  const nlohmann::json& hand = scene.devices[0].operator_spec;
  const double f_cont = 1.4;  // the Phantom Premium profile's continuous force
  const PopulationRanges p;
  for (int k = 1; k <= 40; ++k) {
    PopulationDraw d, again, other;
    const auto a = sample_operator(hand, "s.json: operator", f_cont, {scene.seed, k}, d);
    CHECK(a == sample_operator(hand, "s.json: operator", f_cont, {scene.seed, k}, again));
    CHECK(a != sample_operator(hand, "s.json: operator", f_cont, {scene.seed + 1, k}, other));
    CHECK(d.sample == k);
    const GraspRanges& g = d.firm_grasp ? p.firm : p.light;
    CHECK(a["mass"].get<double>() >= p.hand_mass.lo);
    CHECK(a["mass"].get<double>() <= p.hand_mass.hi);
    CHECK(a["grip_damping"].get<double>() >= g.grip_damping.lo);
    CHECK(a["grip_damping"].get<double>() <= g.grip_damping.hi);
    CHECK(a["stiffness"].get<double>() >= g.arm_stiffness.lo);
    CHECK(a["stiffness"].get<double>() <= g.arm_stiffness.hi);
    // The script's numbers follow the draws: the press is a fraction of the continuous force.
    const double press = a["script"][1]["force"].get<double>();
    CHECK(press == d.press_force_N);
    CHECK(press >= p.press_fraction.lo * f_cont);
    CHECK(press <= p.press_fraction.hi * f_cont);
    CHECK(a["script"][0]["speed"].get<double>() == d.landing_speed_m_per_s);
    CHECK(a["script"][3]["amplitude"].get<double>() == d.cycle_amplitude_m);
  }
  // A scene whose operator is not a hand has no population.
  const auto push = haptic::load_scene(haptic::test::scene_path("flat_wall.json"));
  PopulationDraw d;
  CHECK_THROWS_WITH(sample_operator(push.devices[0].operator_spec, "w.json: operator", 1.0, {1, 1}, d),
                    Catch::Contains("w.json: operator: operator population sample 1: the scene's operator must be a "
                                    "\"hand\" (found \"constant_push\")"));
}

TEST_CASE("population: a scene's sample reaches the built device, drawn with the device's continuous force",
          "[population]") {
  const auto scene = haptic::load_scene(haptic::test::scene_path("paper/flat_surface.json"));
  auto engine = haptic::build_engine(haptic::with_operator_sample(scene, 3), haptic::test::registry());
  const haptic::Simulation* sim = engine->device().simulation();
  REQUIRE(sim != nullptr);
  const auto& op = sim->operator_description();
  REQUIRE(op.population.has_value());
  PopulationDraw expected;
  const auto section = sample_operator(scene.devices[0].operator_spec, "", engine->device().info().continuous_force_N,
                                       {scene.seed, 3}, expected);
  CHECK(op.section == section);
  CHECK(op.population->press_force_N == expected.press_force_N);
  CHECK(op.type == "hand");
  // press, hold, cycles hold the contact; the hold after the press continues it; after the script, holding still.
  REQUIRE(op.segments.size() == scene.devices[0].operator_spec["script"].size() + 1);
  CHECK(op.segments.back().type == "end");
  CHECK(op.segments.back().holds_contact);
  // Sample 0 is the scene's own hand, and no population.
  auto own = haptic::build_engine(scene, haptic::test::registry());
  CHECK(own->device().simulation()->operator_description().section == scene.devices[0].operator_spec);
  CHECK_FALSE(own->device().simulation()->operator_description().population.has_value());
}
