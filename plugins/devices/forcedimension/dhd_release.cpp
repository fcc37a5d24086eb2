#include "dhd_release.hpp"

#include <tuple>

namespace haptic::plugins::forcedimension {
namespace {

auto key(const DhdRelease& r) { return std::make_tuple(r.major, r.minor, r.release); }
constexpr DhdRelease kOldest{3, 10, 0};    // the first with dhdGetMaxForce that a header confirms
constexpr DhdRelease kBeyond{3, 18, 0};    // past the newest header read (3.17.5)

}  // namespace

std::string DhdRelease::text(bool with_revision) const {
  std::string t = std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(release);
  if (with_revision) t += "." + std::to_string(revision);
  return t;
}

int dhd_status_entries(const DhdRelease& r) {
  if (key(r) < key(DhdRelease{3, 7, 0})) return 15;
  if (key(r) < key(DhdRelease{3, 11, 0})) return 16;
  return 17;
}

const char* dhd_supported_releases() {
  return "3.10.0 to 3.17.x (confirmed from the vendor's headers: 3.10.0, 3.11.1 and 3.17.5)";
}

std::string dhd_unsupported_reason(const DhdRelease& r) {
  if (key(r) < key(kOldest)) {
    if (r.major == 3 && key(r) < key(DhdRelease{3, 8, 0}))
      return "it has no dhdGetMaxForce (3.7.x and older do not), so the plugin cannot read the "
             "device's force limit";
    return "it is older than the oldest release the plugin was checked against";
  }
  if (!(key(r) < key(kBeyond)))
    return "it is newer than the newest release the plugin was checked against: its dhdGetStatus "
           "and error codes may differ";
  return {};
}

}  // namespace haptic::plugins::forcedimension
