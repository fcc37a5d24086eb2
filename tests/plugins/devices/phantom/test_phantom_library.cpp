// Finding libHD.so: the environment wins, failures say what to install, a
// missing function is named.
#include <catch2/catch.hpp>

#include <dlfcn.h>

#include <filesystem>

#include "haptic/errors.hpp"
// Last: it #defines the HD names.
#include "phantom_test_support.hpp"

using namespace haptic;
using namespace haptic::test::phantom;
using Catch::Matchers::Contains;

TEST_CASE("phantom: a missing libHD.so names the library, the search and what to install", "[phantom]") {
  const ScopedEnv env("HAPTIC_HD_LIBRARY", nullptr);
  auto config = settings();
  // A process that already loaded some libHD.so (the stand-in, when all
  // tests run in one process) would find it by name: use a name nobody has.
  if (void* h = dlopen("libHD.so", RTLD_LAZY | RTLD_NOLOAD)) {
    dlclose(h);
    config.library = "libHD-absent.so";
  }
  PhantomDevice device(config);
  try {
    device.open();
    FAIL("open() should have thrown");
  } catch (const DeviceError& e) {
    const std::string m = e.what();
    CHECK_THAT(m, Contains("cannot load the OpenHaptics HD library \"" + config.library + "\""));
    CHECK_THAT(m, Contains("LD_LIBRARY_PATH") && Contains("cannot open shared object file"));
    CHECK_THAT(m, Contains("OpenHaptics for Linux") && Contains("libPhantomIOLib42.so") &&
                      Contains("libncurses.so.5") && Contains("HAPTIC_HD_LIBRARY"));
  }
}

TEST_CASE("phantom: HAPTIC_HD_LIBRARY wins over the scene's library path", "[phantom]") {
  auto& s = fresh_standin();
  SECTION("a wrong environment path fails even with a good scene path") {
    const ScopedEnv env("HAPTIC_HD_LIBRARY", "/nonexistent/openhaptics/libHD.so");
    auto config = settings();
    config.library = HAPTIC_STANDIN_HD;
    PhantomDevice device(config);
    CHECK_THROWS_WITH(device.open(), Contains("/nonexistent/openhaptics/libHD.so"));
    CHECK(s.standin_device_open() == 0);
  }
  SECTION("a good environment path works with a wrong scene path") {
    const auto env = use_standin();
    auto config = settings();
    config.library = "/nonexistent/libHD.so";
    PhantomDevice device(config);
    device.open();
    CHECK(s.standin_device_open() == 1);
  }
  SECTION("without the environment, a relative scene path resolves against the scene") {
    const ScopedEnv env("HAPTIC_HD_LIBRARY", nullptr);
    const std::filesystem::path standin(HAPTIC_STANDIN_HD);
    auto config = settings();
    config.scene_dir = standin.parent_path().parent_path();
    config.library = (standin.parent_path().filename() / standin.filename()).string();
    PhantomDevice device(config);
    device.open();
    CHECK(s.standin_device_open() == 1);
    CHECK(std::filesystem::equivalent(device.library_path(), standin));
  }
}

TEST_CASE("phantom: a libHD.so without a function the plugin needs names the function", "[phantom]") {
  const ScopedEnv env("HAPTIC_HD_LIBRARY", HAPTIC_STANDIN_HD_BROKEN);
  PhantomDevice device(settings());
  try {
    device.open();
    FAIL("open() should have thrown");
  } catch (const DeviceError& e) {
    CHECK_THAT(e.what(), Contains("no function \"hdUpdateCalibration\"") &&
                             Contains("standin_broken/libHD.so") && Contains("OpenHaptics"));
  }
}

TEST_CASE("phantom: a libHD.so whose driver library is missing names that library", "[phantom]") {
  const ScopedEnv env("HAPTIC_HD_LIBRARY", HAPTIC_STANDIN_HD_NEEDS_IO);
  PhantomDevice device(settings());
  try {
    device.open();
    FAIL("open() should have thrown");
  } catch (const DeviceError& e) {
    CHECK_THAT(e.what(), Contains("a library it needs is missing: libPhantomIOLib42.so") &&
                             Contains("standin_needs_io/libHD.so"));
  }
}
