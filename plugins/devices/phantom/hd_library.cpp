#include "hd_library.hpp"

#include <cstdlib>
#include <sstream>

#include <boost/system/system_error.hpp>

#include "haptic/errors.hpp"

namespace haptic::plugins::phantom {
namespace {

constexpr const char* kInstallAdvice =
    "Install 3D Systems' OpenHaptics for Linux (it provides libHD.so, normally in /usr/lib or "
    "/usr/lib64) and your device's driver (Phantom Premium/Desktop/Omni: the PHANToM Device "
    "Drivers with libPhantomIOLib42.so; Touch: the Touch device driver). libHD.so also needs "
    "libncurses.so.5 (Debian 12 / Ubuntu 22.04: apt install libncurses5). Or set "
    "HAPTIC_HD_LIBRARY=/path/to/libHD.so (it wins over the scene's device.library). "
    "See docs/phantom.md.";

std::string filename_of(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::string loader_search_description() {
  const char* ld = std::getenv("LD_LIBRARY_PATH");
  std::string text = "the dynamic loader's search: LD_LIBRARY_PATH=";
  text += (ld && *ld) ? ld : "(unset)";
  text += ", the ld.so cache (/etc/ld.so.conf*), /lib, /usr/lib and their multiarch folders";
  return text;
}

// dlerror says "<name>: cannot open shared object file: ..." for whichever
// object was missing: libHD.so itself or one of its dependencies.
std::string missing_object(const std::string& loader_message) {
  const std::string marker = ": cannot open shared object file";
  const auto at = loader_message.find(marker);
  if (at == std::string::npos) return {};
  const std::string prefix = "dlerror system message: ";  // Boost.DLL's wrapping
  auto from = loader_message.rfind(prefix, at);
  from = from == std::string::npos ? 0 : from + prefix.size();
  return loader_message.substr(from, at - from);
}

// The loader's own words, without Boost.DLL's wrapping around them.
std::string loader_reason(const std::string& what) {
  const std::string prefix = "dlerror system message: ";
  const auto from = what.find(prefix);
  if (from == std::string::npos) return what;
  std::string reason = what.substr(from + prefix.size());
  if (const auto end = reason.rfind("): "); end != std::string::npos) reason.erase(end);
  return reason;
}

}  // namespace

std::vector<std::string> HdLibrary::candidates(const std::string& configured,
                                               const std::filesystem::path& scene_dir) {
  if (const char* env = std::getenv("HAPTIC_HD_LIBRARY"); env && *env) return {env};
  std::string name = configured.empty() ? std::string("libHD.so") : configured;
  if (name.find('/') != std::string::npos) {
    std::filesystem::path p(name);
    if (p.is_relative() && !scene_dir.empty()) p = scene_dir / p;
    return {p.lexically_normal().string()};
  }
  return {name};
}

template <class F>
void HdLibrary::resolve(F*& slot, const char* name) {
  if (!library_.has(name))
    throw DeviceError("phantom: " + path_ + " has no function \"" + name +
                      "\": it is not OpenHaptics' HD library, or an incomplete or too old one "
                      "(the plugin needs OpenHaptics 3.0 or later). Install OpenHaptics for "
                      "Linux and point HAPTIC_HD_LIBRARY at its libHD.so.");
  slot = &library_.get<F>(name);
}

std::unique_ptr<HdLibrary> HdLibrary::load(const std::vector<std::string>& candidates) {
  std::unique_ptr<HdLibrary> lib(new HdLibrary);
  std::ostringstream tried;
  std::string last_reason;
  bool loaded = false;
  for (const auto& candidate : candidates) {
    const bool bare = candidate.find('/') == std::string::npos;
    tried << "\n  " << candidate;
    if (bare) tried << " (through " << loader_search_description() << ")";
    try {
      // rtld_now: a missing dependency fails here, not inside the servo loop.
      auto mode = boost::dll::load_mode::rtld_now;
      if (bare) mode = mode | boost::dll::load_mode::search_system_folders;
      lib->library_.load(candidate, mode);
      loaded = true;
      lib->path_ = candidate;
      break;
    } catch (const boost::system::system_error& e) {
      last_reason = loader_reason(e.what());
      tried << ": " << last_reason;
    }
  }
  if (!loaded) {
    const std::string wanted = candidates.empty() ? std::string("libHD.so") : candidates.front();
    std::string message = "phantom: cannot load the OpenHaptics HD library \"" + wanted + "\".";
    const std::string missing = missing_object(last_reason);
    if (!missing.empty() && filename_of(missing) != filename_of(wanted))
      message += " The library was found, but a library it needs is missing: " + missing + ".";
    message += " Tried:" + tried.str() + "\n" + kInstallAdvice;
    throw DeviceError(message);
  }
  // Name the file actually loaded (the loader may have found it anywhere).
  try {
    lib->path_ = lib->library_.location().string();
  } catch (const boost::system::system_error&) {
  }
  lib->resolve(lib->initDevice, "hdInitDevice");
  lib->resolve(lib->disableDevice, "hdDisableDevice");
  lib->resolve(lib->makeCurrentDevice, "hdMakeCurrentDevice");
  lib->resolve(lib->getCurrentDevice, "hdGetCurrentDevice");
  lib->resolve(lib->beginFrame, "hdBeginFrame");
  lib->resolve(lib->endFrame, "hdEndFrame");
  lib->resolve(lib->getError, "hdGetError");
  lib->resolve(lib->getErrorString, "hdGetErrorString");
  lib->resolve(lib->enable, "hdEnable");
  lib->resolve(lib->disable, "hdDisable");
  lib->resolve(lib->getDoublev, "hdGetDoublev");
  lib->resolve(lib->getIntegerv, "hdGetIntegerv");
  lib->resolve(lib->getString, "hdGetString");
  lib->resolve(lib->setDoublev, "hdSetDoublev");
  lib->resolve(lib->checkCalibration, "hdCheckCalibration");
  lib->resolve(lib->updateCalibration, "hdUpdateCalibration");
  lib->resolve(lib->startScheduler, "hdStartScheduler");
  lib->resolve(lib->stopScheduler, "hdStopScheduler");
  lib->resolve(lib->setSchedulerRate, "hdSetSchedulerRate");
  lib->resolve(lib->scheduleSynchronous, "hdScheduleSynchronous");
  lib->resolve(lib->scheduleAsynchronous, "hdScheduleAsynchronous");
  lib->resolve(lib->unschedule, "hdUnschedule");
  return lib;
}

}  // namespace haptic::plugins::phantom
