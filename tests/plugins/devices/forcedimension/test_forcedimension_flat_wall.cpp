// The flat-wall scene run through `forcedimension` on the stand-in (the
// engine's own real-time loop calls read/write each period) against the same
// scene on `simulated`, once per SDK release the plugin supports. The
// stand-in's handle is a simulated device built from the same scene section,
// so the two runs share the physics and differ only in the path: the DHD API
// of that release, the axis permutation, the real-time loop.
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
// Last: it #defines the DHD names.
#include "forcedimension_test_support.hpp"

using namespace haptic;
using namespace haptic::test::forcedimension;
using Catch::Matchers::Contains;

namespace {

using haptic::test::run_flat_wall;
using Run = haptic::test::FlatWallRun;

const std::vector<std::string> kOverrides{"device.plugin=forcedimension"};

}  // namespace

TEST_CASE("forcedimension: flat wall on the stand-in matches simulated within 1 um and 1 mN, "
          "on every supported SDK release",
          "[forcedimension][flat_wall]") {
  const SupportedRelease release = GENERATE(from_range(kSupportedReleases));
  INFO("SDK " << release.release);
  const Scene simulated = load_scene(haptic::test::scene_path("flat_wall.json"));
  const Scene fd = load_scene(haptic::test::scene_path("flat_wall.json"), kOverrides);
  REQUIRE(simulated.devices[0].device.plugin == "simulated");
  REQUIRE(fd.devices[0].device.plugin == "forcedimension");

  const Run reference = run_flat_wall(simulated, false);
  REQUIRE(reference.report.stop_reason.empty());

  auto& s = fresh_standin();
  REQUIRE(s.standin_set_release(release.release) == 0);
  const auto env = use_standin();
  auto handle = build_device(simulated, haptic::test::registry());  // its simulated device, with its operator
  handle->open();
  handle->enable_forces();
  s.standin_attach_device(handle.get(), 1.0 / handle->info().rate_hz);
  const Run on_fd = run_flat_wall(fd, true);
  s.standin_attach_device(nullptr, 0.0);

  REQUIRE(on_fd.report.stop_reason.empty());
  REQUIRE(on_fd.report.ticks == reference.report.ticks);
  REQUIRE(on_fd.y_m.size() == reference.y_m.size());
  REQUIRE(reference.y_m.size() > 500);
  double max_dy = 0.0, max_df = 0.0;
  for (std::size_t i = 0; i < reference.y_m.size(); ++i) {
    max_dy = std::max(max_dy, std::abs(on_fd.y_m[i] - reference.y_m[i]));
    max_df = std::max(max_df, std::abs(on_fd.fy_N[i] - reference.fy_N[i]));
  }
  INFO("max |dy| = " << max_dy * 1e6 << " um, max |dFy| = " << max_df * 1e3 << " mN");
  CHECK(max_dy <= 1e-6);
  CHECK(max_df <= 1e-3);
  // Both settle on the wall: 1 N push / 0.8 N/mm = 1.25 mm, give or take
  // friction and one encoder count.
  CHECK(-on_fd.y_m.back() == Approx(1.25e-3).margin(0.1e-3));
  // Forces pushed up (engine +y = DHD +z) while touching, zero at the end.
  CHECK(*std::max_element(on_fd.fy_N.begin(), on_fd.fy_N.end()) > 0.5);
  CHECK(s.output_force().norm() == 0.0);
  CHECK(s.standin_device_open(0) == 0);  // engine.stop() closed it
  CHECK(s.standin_watchdog(0) == 32);    // set, in expert mode
  CHECK(s.standin_expert_mode() == 0);
}

TEST_CASE("forcedimension: flat wall: a device lost mid-run stops the engine with the DHD message",
          "[forcedimension][flat_wall]") {
  const Scene fd = load_scene(haptic::test::scene_path("flat_wall.json"), kOverrides);
  auto& s = fresh_standin();
  const auto env = use_standin();
  const double pressed[3] = {0.0, 0.0, -0.5e-3}, still[3] = {0.0, 0.0, 0.0};  // 0.5 mm into the floor
  s.standin_set_state(0, pressed, still);
  s.standin_lose_device(0, 400);  // read + write per tick: lost after ~200 ticks
  const Run r = run_flat_wall(fd, true);
  CHECK_THAT(r.report.stop_reason, Contains("DHD_ERROR_COM") && Contains("omega.3 serial 11001"));
  CHECK(r.report.ticks < 400);
  CHECK(r.report.ticks > 100);
  CHECK(s.output_force().norm() == 0.0);
  CHECK(s.standin_forces_enabled(0) == 0);
  CHECK(s.standin_device_open(0) == 0);
}
