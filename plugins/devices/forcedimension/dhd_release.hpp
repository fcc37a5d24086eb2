#pragma once
// The Force Dimension SDK release behind a libdhd.so (dhdGetSDKVersion), and
// what differs between the releases in the field as far as the plugin is
// concerned. docs/forcedimension.md gives, per release, where each fact comes
// from and which are not confirmed.
#include <string>

namespace haptic::plugins::forcedimension {

struct DhdRelease {
  int major = 0, minor = 0, release = 0, revision = 0;

  // "3.11.1"; with_revision adds the build: "3.11.1.4321".
  std::string text(bool with_revision = false) const;
};

// How many ints dhdGetStatus writes in this release (its DHD_MAX_STATUS):
// 15 before 3.7, 16 up to 3.10, 17 from 3.11 (DHD_STATUS_AXISCHECKED).
int dhd_status_entries(const DhdRelease& r);

// Empty when the plugin supports `r`; otherwise why it does not, for a message.
std::string dhd_unsupported_reason(const DhdRelease& r);

// The releases the plugin supports, for messages and docs.
const char* dhd_supported_releases();

}  // namespace haptic::plugins::forcedimension
