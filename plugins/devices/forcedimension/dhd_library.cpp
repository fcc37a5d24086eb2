#include "dhd_library.hpp"

#include "haptic/errors.hpp"
#include "vendor_library.hpp"

namespace haptic::plugins::forcedimension {
namespace {

constexpr const char* kDefaultName = "libdhd.so";
// A bare name not found by the loader is also tried here: the SDK is an
// archive, and its library is often copied to /usr/local/lib by hand
// without running ldconfig.
constexpr const char* kExtraFolder = "/usr/local/lib";

constexpr const char* kInstallAdvice =
    "Install Force Dimension's SDK for Linux (https://www.forcedimension.com/software/sdk): "
    "unpack it and copy the libdhd.so from its lib folder to /usr/local/lib (then run "
    "sudo ldconfig), or set HAPTIC_DHD_LIBRARY=/path/to/libdhd.so (it wins over the scene's "
    "device.library). The user running haptic also needs access to the device's USB port "
    "(root, or a udev rule for the device). See docs/forcedimension.md.";

}  // namespace

std::vector<std::string> DhdLibrary::candidates(const std::string& configured,
                                                const std::filesystem::path& scene_dir) {
  return devices::vendor_library_candidates("HAPTIC_DHD_LIBRARY", configured, kDefaultName, scene_dir,
                                            {kExtraFolder});
}

template <class F>
void DhdLibrary::resolve(F*& slot, const char* name) {
  if (!library_.has(name))
    throw DeviceError("forcedimension: " + path_ + " has no function \"" + name +
                      "\": it is not Force Dimension's DHD library, or an incomplete one (the "
                      "plugin supports SDK " + dhd_supported_releases() + "). Install a "
                      "supported Force Dimension SDK and point HAPTIC_DHD_LIBRARY at its "
                      "libdhd.so.");
  slot = &library_.get<F>(name);
}

// Before any other symbol: a release without dhdGetMaxForce (3.7.x) is named
// as such, not reported as a library with a function missing.
void DhdLibrary::check_release() {
  dhd::GetSDKVersionFn* version = nullptr;
  resolve(version, "dhdGetSDKVersion");
  version(&release_.major, &release_.minor, &release_.release, &release_.revision);
  const std::string reason = dhd_unsupported_reason(release_);
  if (!reason.empty())
    throw DeviceError("forcedimension: " + path_ + " is Force Dimension SDK " + release_.text(true) +
                      ", which this plugin does not support: " + reason + ". Supported: " +
                      dhd_supported_releases() + ". Install a supported SDK and point "
                      "HAPTIC_DHD_LIBRARY at its libdhd.so (docs/forcedimension.md).");
}

std::unique_ptr<DhdLibrary> DhdLibrary::load(const std::vector<std::string>& candidates) {
  std::unique_ptr<DhdLibrary> lib(new DhdLibrary);
  lib->path_ = devices::load_vendor_library(lib->library_, candidates,
                                            {"forcedimension", "the Force Dimension DHD library", kInstallAdvice});
  lib->check_release();
  lib->resolve(lib->getDeviceCount, "dhdGetDeviceCount");
  lib->resolve(lib->open, "dhdOpen");
  lib->resolve(lib->openID, "dhdOpenID");
  lib->resolve(lib->openSerial, "dhdOpenSerial");
  lib->resolve(lib->close, "dhdClose");
  lib->resolve(lib->getSerialNumber, "dhdGetSerialNumber");
  lib->resolve(lib->getSystemType, "dhdGetSystemType");
  lib->resolve(lib->getSystemName, "dhdGetSystemName");
  lib->resolve(lib->hasWrist, "dhdHasWrist");
  lib->resolve(lib->enableForce, "dhdEnableForce");
  lib->resolve(lib->getPosition, "dhdGetPosition");
  lib->resolve(lib->getLinearVelocity, "dhdGetLinearVelocity");
  lib->resolve(lib->setForce, "dhdSetForce");
  lib->resolve(lib->getButtonMask, "dhdGetButtonMask");
  lib->resolve(lib->getStatus, "dhdGetStatus");
  lib->resolve(lib->getMaxForce, "dhdGetMaxForce");
  lib->resolve(lib->setWatchdog, "dhdSetWatchdog");
  lib->resolve(lib->enableExpertMode, "dhdEnableExpertMode");
  lib->resolve(lib->disableExpertMode, "dhdDisableExpertMode");
  lib->resolve(lib->errorGetLast, "dhdErrorGetLast");
  lib->resolve(lib->errorGetStr, "dhdErrorGetStr");
  return lib;
}

}  // namespace haptic::plugins::forcedimension
