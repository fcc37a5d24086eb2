#pragma once
// Force Dimension's libdhd.so loaded at run time (Boost.DLL) with every
// function the plugin uses resolved by name up front, so a missing library
// or symbol fails at open() with a message that says what to install, never
// later in the servo loop. The SDK release is checked first: a release the
// plugin does not support is refused by name, with the supported ones.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <boost/dll/shared_library.hpp>

#include "dhd_api.hpp"
#include "dhd_release.hpp"

namespace haptic::plugins::forcedimension {

class DhdLibrary {
 public:
  // Where to look: `$HAPTIC_DHD_LIBRARY` when set (it wins), else
  // `configured`: a bare file name goes through the dynamic loader's search
  // (then /usr/local/lib, where a copied SDK library often lives); a
  // relative path resolves against `scene_dir`.
  static std::vector<std::string> candidates(const std::string& configured,
                                             const std::filesystem::path& scene_dir);

  // Loads the first candidate that loads; throws DeviceError naming the
  // library, every path tried with the loader's reason, and what to install;
  // or the SDK release when the plugin does not support it; or the first
  // missing function and the library it is missing from.
  static std::unique_ptr<DhdLibrary> load(const std::vector<std::string>& candidates);

  const std::string& path() const { return path_; }
  const DhdRelease& release() const { return release_; }

  dhd::GetDeviceCountFn* getDeviceCount = nullptr;
  dhd::OpenFn* open = nullptr;
  dhd::OpenIDFn* openID = nullptr;
  dhd::OpenSerialFn* openSerial = nullptr;
  dhd::CloseFn* close = nullptr;
  dhd::GetSerialNumberFn* getSerialNumber = nullptr;
  dhd::GetSystemTypeFn* getSystemType = nullptr;
  dhd::GetSystemNameFn* getSystemName = nullptr;
  dhd::HasFn* hasWrist = nullptr;
  dhd::EnableForceFn* enableForce = nullptr;
  dhd::GetVector3Fn* getPosition = nullptr;
  dhd::GetVector3Fn* getLinearVelocity = nullptr;
  dhd::SetForceFn* setForce = nullptr;
  dhd::GetButtonMaskFn* getButtonMask = nullptr;
  dhd::GetStatusFn* getStatus = nullptr;
  dhd::GetMaxForceFn* getMaxForce = nullptr;
  dhd::SetWatchdogFn* setWatchdog = nullptr;
  dhd::ExpertModeFn* enableExpertMode = nullptr;
  dhd::ExpertModeFn* disableExpertMode = nullptr;
  dhd::ErrorGetLastFn* errorGetLast = nullptr;
  dhd::ErrorGetStrFn* errorGetStr = nullptr;

 private:
  DhdLibrary() = default;
  template <class F>
  void resolve(F*& slot, const char* name);

  void check_release();

  boost::dll::shared_library library_;
  std::string path_;
  DhdRelease release_;
};

}  // namespace haptic::plugins::forcedimension
