// The flat-wall scene run through `phantom` on the stand-in (the HD scheduler
// drives the engine's tick in real time) against the same scene on
// `simulated` (the engine's own loop), once per OpenHaptics release the
// plugin supports. The stand-in's tip is a simulated device built from the
// same scene section, so the two runs share the physics and differ only in
// the path: HD API, mm <-> m, the HD scheduler thread, measured periods.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "haptic/scene_builder.hpp"
#include "haptic/engine.hpp"
#include "haptic/errors.hpp"
#include "haptic/recorder.hpp"
#include "haptic/scene.hpp"
#include "haptic/simulator.hpp"
#include "../flat_wall_run.hpp"
#include "test_paths.hpp"
// Last: it #defines the HD names.
#include "phantom_test_support.hpp"

using namespace haptic;
using namespace haptic::test::phantom;
using Catch::Matchers::Contains;

namespace {

using haptic::test::run_flat_wall;
using Run = haptic::test::FlatWallRun;

}  // namespace

TEST_CASE("phantom: flat wall on the stand-in matches simulated within 1 um and 1 mN, on every "
          "supported OpenHaptics release",
          "[phantom][flat_wall]") {
  const char* release = GENERATE(from_range(kSupportedReleases));
  INFO("HD_VERSION " << release);
  const Scene simulated = load_scene(haptic::test::scene_path("flat_wall.json"));
  const std::vector<std::string> overrides{"device.plugin=phantom"};
  const Scene phantom = load_scene(haptic::test::scene_path("flat_wall.json"), overrides);
  REQUIRE(simulated.devices[0].device.plugin == "simulated");
  REQUIRE(phantom.devices[0].device.plugin == "phantom");

  const Run reference = run_flat_wall(simulated, false);
  REQUIRE(reference.report.stop_reason.empty());

  auto& s = fresh_standin();
  s.standin_set_release(release);
  const auto env = use_standin();
  auto tip = build_device(simulated, haptic::test::registry());  // its simulated device, with its operator
  tip->open();
  tip->enable_forces();
  s.standin_attach_device(tip.get());
  s.standin_hold_until_servo(1);  // no motion while open() calibrates
  const Run on_phantom = run_flat_wall(phantom, false);
  s.standin_attach_device(nullptr);

  REQUIRE(on_phantom.report.stop_reason.empty());
  REQUIRE(on_phantom.report.ticks == reference.report.ticks);
  REQUIRE(on_phantom.y_m.size() == reference.y_m.size());
  REQUIRE(reference.y_m.size() > 500);
  double max_dy = 0.0, max_df = 0.0;
  for (std::size_t i = 0; i < reference.y_m.size(); ++i) {
    max_dy = std::max(max_dy, std::abs(on_phantom.y_m[i] - reference.y_m[i]));
    max_df = std::max(max_df, std::abs(on_phantom.fy_N[i] - reference.fy_N[i]));
  }
  INFO("max |dy| = " << max_dy * 1e6 << " um, max |dFy| = " << max_df * 1e3 << " mN");
  CHECK(max_dy <= 1e-6);  // well under one 30 um encoder count
  CHECK(max_df <= 1e-3);
  // Both settle on the wall: 1 N push / 0.8 N/mm = 1.25 mm, give or take the
  // 0.04 N friction band (0.05 mm) and one encoder count.
  const double depth = -on_phantom.y_m.back();
  CHECK(depth == Approx(1.25e-3).margin(0.1e-3));
  // The run ended with zero force at the stand-in's motors.
  CHECK(s.output_force().norm() == 0.0);
}

TEST_CASE("phantom: flat wall: HD_COMM_ERROR mid-run stops the engine with the HD message",
          "[phantom][flat_wall]") {
  const std::vector<std::string> overrides{"device.plugin=phantom"};
  const Scene phantom = load_scene(haptic::test::scene_path("flat_wall.json"), overrides);
  auto& s = fresh_standin();
  const auto env = use_standin();
  s.standin_freeze(1);
  const double above_mm[3] = {0.0, -0.5, 0.0};  // pressed 0.5 mm into the floor
  const double still[3] = {0.0, 0.0, 0.0};
  s.standin_set_state(above_mm, still);
  s.standin_inject_error(HD_COMM_ERROR, 200);
  const Run r = run_flat_wall(phantom, false);
  CHECK_THAT(r.report.stop_reason, Contains("HD_COMM_ERROR") && Contains("communication"));
  CHECK(r.report.ticks < 400);
  CHECK(s.output_force().norm() == 0.0);
  CHECK(s.standin_forces_enabled() == 0);
  CHECK(s.standin_device_open() == 0);  // engine.stop() closed it
}
