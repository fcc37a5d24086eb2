#pragma once
// OpenHaptics' libHD.so loaded at run time (Boost.DLL) with every function
// the plugin uses resolved by name up front, so a missing library or symbol
// fails at open() with a message that says what to install, never later in
// the servo callback.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <boost/dll/shared_library.hpp>

#include "hd_api.hpp"

namespace haptic::plugins::phantom {

class HdLibrary {
 public:
  // Where to look: `$HAPTIC_HD_LIBRARY` when set (it wins), else `configured`
  // (a bare file name goes through the dynamic loader's search; a relative
  // path resolves against `scene_dir`).
  static std::vector<std::string> candidates(const std::string& configured,
                                             const std::filesystem::path& scene_dir);

  // Loads the first candidate that loads; throws DeviceError naming the
  // library, every path tried, the loader's reason and what to install, or
  // the first missing function and the library it is missing from.
  static std::unique_ptr<HdLibrary> load(const std::vector<std::string>& candidates);

  const std::string& path() const { return path_; }

  hd::InitDeviceFn* initDevice = nullptr;
  hd::DeviceFn* disableDevice = nullptr;
  hd::DeviceFn* makeCurrentDevice = nullptr;
  hd::GetCurrentDeviceFn* getCurrentDevice = nullptr;
  hd::DeviceFn* beginFrame = nullptr;
  hd::DeviceFn* endFrame = nullptr;
  hd::GetErrorFn* getError = nullptr;
  hd::GetErrorStringFn* getErrorString = nullptr;
  hd::EnableFn* enable = nullptr;
  hd::EnableFn* disable = nullptr;
  hd::GetDoublevFn* getDoublev = nullptr;
  hd::GetIntegervFn* getIntegerv = nullptr;
  hd::GetStringFn* getString = nullptr;
  hd::SetDoublevFn* setDoublev = nullptr;
  hd::CheckCalibrationFn* checkCalibration = nullptr;
  hd::UpdateCalibrationFn* updateCalibration = nullptr;
  hd::VoidFn* startScheduler = nullptr;
  hd::VoidFn* stopScheduler = nullptr;
  hd::SetSchedulerRateFn* setSchedulerRate = nullptr;
  hd::ScheduleSynchronousFn* scheduleSynchronous = nullptr;
  hd::ScheduleAsynchronousFn* scheduleAsynchronous = nullptr;
  hd::UnscheduleFn* unschedule = nullptr;

 private:
  HdLibrary() = default;
  template <class F>
  void resolve(F*& slot, const char* name);

  boost::dll::shared_library library_;
  std::string path_;
};

}  // namespace haptic::plugins::phantom
