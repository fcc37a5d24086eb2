// The plugin against each OpenHaptics release the stand-in plays: the
// supported ones open (3.4x and 3.5x with a warning), the others are refused
// by name and the device is closed again with force output never on.
#include <catch2/catch.hpp>

#include "haptic/errors.hpp"
#include "hd_release.hpp"
// Last: it #defines the HD names.
#include "phantom_test_support.hpp"

using namespace haptic;
using namespace haptic::test::phantom;
using Catch::Matchers::Contains;

TEST_CASE("phantom: every supported OpenHaptics release opens and names itself", "[phantom][releases]") {
  const char* release = GENERATE(from_range(kSupportedReleases));
  INFO("HD_VERSION " << release);
  auto& s = fresh_standin();
  s.standin_set_release(release);
  const auto env = use_standin();
  PhantomDevice device(settings());
  device.open();
  const bool unconfirmed = release[2] == '4' || release[2] == '5';
  CHECK(device.nominal().hd_release == (unconfirmed ? std::string("3.") + release[2] + "0" : release));
  if (unconfirmed) {
    REQUIRE(device.warnings().size() == 1);
    CHECK_THAT(device.warnings().front(), Contains("checked against the 3.30 headers") &&
                                              Contains("hardware checks of docs/phantom.md"));
  } else {
    CHECK(device.warnings().empty());
  }
  device.enable_forces();
  CHECK(s.standin_forces_enabled() == 1);
  device.close();
  CHECK(s.standin_device_open() == 0);
}

TEST_CASE("phantom: an OpenHaptics release the plugin does not support is refused with zero force",
          "[phantom][releases]") {
  struct Case {
    const char* reported;  // null: hdGetString(HD_VERSION) fails
    const char* message;
  };
  const Case c = GENERATE(Case{"2.0", "is OpenHaptics 2.00 (HD_VERSION \"2.0\"), which this plugin does not"},
                          Case{"3.60", "is OpenHaptics 3.60"}, Case{"4.0.1", "is OpenHaptics 4.00"},
                          Case{"", "reports OpenHaptics release \"\""},
                          Case{"\xff\xfe not UTF-8", "reports OpenHaptics release \"?? not UTF-8\""},
                          Case{"3.x", "which the plugin cannot read as one"},
                          Case{nullptr, "hdGetString(HD_VERSION) failed: HD_INVALID_ENUM"});
  INFO("HD_VERSION " << (c.reported ? c.reported : "(fails)"));
  auto& s = fresh_standin();
  s.standin_set_release(c.reported);
  const auto env = use_standin();
  PhantomDevice device(settings());
  try {
    device.open();
    FAIL("open() should have refused the release");
  } catch (const DeviceError& e) {
    CHECK_THAT(e.what(), Contains("phantom: ") && Contains(c.message) &&
                             Contains("Supported: OpenHaptics 3.00 to 3.3x") &&
                             Contains("HAPTIC_HD_LIBRARY"));
  }
  CHECK(s.standin_device_open() == 0);
  CHECK(s.standin_forces_enabled() == 0);
  CHECK(s.standin_scheduler_running() == 0);
  CHECK(s.output_force().norm() == 0.0);
  DeviceState state;
  CHECK_FALSE(device.read(state));
}

TEST_CASE("phantom: the stand-in plays the release in HAPTIC_STANDIN_HD_RELEASE", "[phantom][releases]") {
  const ScopedEnv release("HAPTIC_STANDIN_HD_RELEASE", "3.00");
  auto& s = fresh_standin();  // reads it as it resets
  const auto env = use_standin();
  PhantomDevice device(settings());
  device.open();
  CHECK(device.nominal().hd_release == "3.00");
  device.close();
  CHECK(s.standin_device_open() == 0);
}

TEST_CASE("phantom: HD_VERSION strings are read in the headers' numbering", "[phantom][releases]") {
  using namespace haptic::plugins::phantom;
  struct Case {
    const char* text;
    int major, minor;
  };
  for (const Case c : {Case{"3.30", 3, 30}, Case{"3.3", 3, 30}, Case{"3.30.0", 3, 30}, Case{"3.00", 3, 0},
                       Case{"3.0.66", 3, 0}, Case{"3.4.0", 3, 40}, Case{"OpenHaptics 3.5.0", 3, 50},
                       Case{"3.30 build 7", 3, 30}}) {
    INFO(c.text);
    HdRelease r;
    REQUIRE(parse_hd_release(c.text, r));
    CHECK(r.major == c.major);
    CHECK(r.minor == c.minor);
  }
  for (const char* bad : {"", "3", "3.", ".30", "3.300", "3.30x", "x3.30!", "3..30", "123.4"}) {
    INFO(bad);
    HdRelease r;
    CHECK_FALSE(parse_hd_release(bad, r));
  }
  HdRelease r;
  CHECK_FALSE(parse_hd_release(nullptr, r));
  CHECK(hd_support(HdRelease{3, 30}) == HdSupport::supported);
  CHECK(hd_support(HdRelease{3, 0}) == HdSupport::supported);
  CHECK(hd_support(HdRelease{3, 40}) == HdSupport::unconfirmed);
  CHECK(hd_support(HdRelease{3, 50}) == HdSupport::unconfirmed);
  CHECK(hd_support(HdRelease{3, 60}) == HdSupport::refused);
  CHECK(hd_support(HdRelease{2, 30}) == HdSupport::refused);
  CHECK(printable_hd_string(nullptr) == "(null)");
  CHECK(printable_hd_string(std::string(300, 'x').c_str()).size() == 64);
}
