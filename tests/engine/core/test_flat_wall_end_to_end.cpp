// scenes/flat_wall.json end to end through the real plugins (simulated
// device, bullet collision, none stabilizer): inside the wall the logged
// force is the stiffness times the quantized penetration, and the constant
// push settles where the spring balances it.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "haptic/scene_builder.hpp"
#include "haptic/engine.hpp"
#include "haptic/recorder.hpp"
#include "haptic/simulator.hpp"
#include "test_paths.hpp"

TEST_CASE("the flat-wall scene logs K times the quantized penetration", "[end_to_end]") {
  const haptic::Scene scene = haptic::load_scene(haptic::test::scene_path("flat_wall.json"));
  auto engine = haptic::build_engine(scene, haptic::test::registry());
  const double K = scene.objects.at(0).material.stiffness_N_per_m;
  const double q = engine->device().info().encoder_resolution_m;
  REQUIRE(K == Approx(800.0));
  REQUIRE(q == Approx(3e-5));

  haptic::Simulator sim(*engine);
  const haptic::Recorder& recorder = sim.record(4000);
  haptic::RunOptions options;
  options.duration_s = scene.duration_s;
  const haptic::RunReport report = sim.run(options);
  REQUIRE(report.stop_reason.empty());
  REQUIRE(recorder.rows() == 2000);

  const auto y = recorder.series("y_m");
  const auto fy = recorder.series("fy_N");
  const auto contact = recorder.series("contact");
  std::size_t inside = 0;
  for (std::size_t i = 0; i < recorder.rows(); ++i) {
    // Measured positions sit on the encoder grid.
    REQUIRE(std::abs(y[i] / q - std::round(y[i] / q)) < 1e-6);
    if (contact[i] > 0) {
      ++inside;
      REQUIRE(fy[i] == Approx(K * -y[i]).margin(1e-9));
    } else {
      REQUIRE(fy[i] == 0.0);
    }
  }
  CHECK(inside > 1000);
  // 1 N on 800 N/m: 1.25 mm deep, within one encoder count.
  CHECK(-y.back() == Approx(1.25e-3).margin(q));
  CHECK(fy.back() == Approx(1.0).margin(K * q));
}

TEST_CASE("a push with nothing to stop it lands on the Premium's workspace end stop", "[end_to_end]") {
  // The floor moved 2 m down, out of reach: the constant push takes the
  // handle down through free space until the profile's 267 mm workspace
  // stops it at y = -133.5 mm (it used to fall on to -1.6 m in 2 s).
  const std::vector<std::string> overrides{"objects.0.position=[\"0 m\", \"-2 m\", \"0 m\"]"};
  const haptic::Scene scene = haptic::load_scene(haptic::test::scene_path("flat_wall.json"), overrides);
  auto engine = haptic::build_engine(scene, haptic::test::registry());
  REQUIRE(engine->device().info().workspace_min_m.y() == Approx(-0.1335));
  haptic::Simulator sim(*engine);
  const haptic::Recorder& recorder = sim.record(4000);
  haptic::RunOptions options;
  options.duration_s = scene.duration_s;
  REQUIRE(sim.run(options).stop_reason.empty());
  const auto y = recorder.series("device.true_y_m");
  CHECK(*std::min_element(y.begin(), y.end()) >= -0.1335 - 1e-12);
  CHECK(y.back() == Approx(-0.1335).margin(1e-9));
  const auto hits = recorder.series("device.end_stop_hits");
  CHECK(hits.back() > 0.0);
}
