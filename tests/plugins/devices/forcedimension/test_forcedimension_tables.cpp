// The plugin's tables of what differs between SDK releases: the status
// array lengths and the supported range, and the device types.
#include <catch2/catch.hpp>

#include <cstdio>

#include "dhd_device_types.hpp"
#include "dhd_release.hpp"
// Last: it #defines the DHD names.
#include "forcedimension_test_support.hpp"

using namespace haptic;
using namespace haptic::test::forcedimension;
using Catch::Matchers::Contains;

TEST_CASE("forcedimension: the newer device types are known, an unknown one is warned about",
          "[forcedimension][releases]") {
  using namespace haptic::plugins::forcedimension;
  CHECK(dhd_device_types().size() == 22);
  for (const int code : {DHD_DEVICE_OMEGA3, 108, 109, 131, 132, 203, 206}) {
    INFO("type " << code);
    REQUIRE(dhd_device_type_name(code));
    CHECK(std::string(dhd_device_type_name(code)).rfind("DHD_DEVICE_", 0) == 0);
  }
  CHECK(dhd_device_type_name(206) == std::string("DHD_DEVICE_SIGMA3"));
  CHECK(dhd_device_type_name(999) == nullptr);

  auto& s = fresh_standin();
  const auto env = use_standin();
  {
    s.standin_set_device(0, 11001, 206, "sigma.3", 0);
    ForceDimensionDevice device(settings());
    device.open();
    CHECK(device.warnings().empty());
  }
  {
    s.standin_set_device(0, 11001, 999, "future.9", 1);
    ForceDimensionDevice device(settings());
    device.open();
    REQUIRE(device.warnings().size() == 1);
    CHECK_THAT(device.warnings().front(),
               Contains("device type 999, which the plugin does not know") && Contains("check the axes"));
  }
}

TEST_CASE("forcedimension: the release facts: status lengths and the supported range",
          "[forcedimension][releases]") {
  using haptic::plugins::forcedimension::DhdRelease;
  using haptic::plugins::forcedimension::dhd_status_entries;
  using haptic::plugins::forcedimension::dhd_unsupported_reason;
  CHECK(dhd_status_entries(DhdRelease{3, 5, 1}) == 15);
  CHECK(dhd_status_entries(DhdRelease{3, 7, 1}) == 16);
  CHECK(dhd_status_entries(DhdRelease{3, 10, 0}) == 16);
  CHECK(dhd_status_entries(DhdRelease{3, 11, 1}) == 17);
  CHECK(dhd_status_entries(DhdRelease{3, 17, 5}) == 17);
  for (const auto& r : kSupportedReleases) {
    DhdRelease d;
    REQUIRE(std::sscanf(r.release, "%d.%d.%d", &d.major, &d.minor, &d.release) == 3);
    CHECK(dhd_unsupported_reason(d).empty());
    CHECK(dhd_status_entries(d) == r.status_entries);
    CHECK(dhd_status_entries(d) <= haptic::plugins::forcedimension::dhd::kStatusBufferEntries);
  }
  CHECK(dhd_unsupported_reason(DhdRelease{3, 17, 9}).empty());
  CHECK_FALSE(dhd_unsupported_reason(DhdRelease{3, 9, 9}).empty());
  CHECK_FALSE(dhd_unsupported_reason(DhdRelease{-1, -1, -1}).empty());
  CHECK_FALSE(dhd_unsupported_reason(DhdRelease{2, 30, 0}).empty());
  CHECK(DhdRelease{3, 11, 1, 4321}.text(true) == "3.11.1.4321");
}
