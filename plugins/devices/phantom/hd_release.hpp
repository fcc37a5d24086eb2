#pragma once
// The OpenHaptics release behind a libHD.so, as hdGetString(HD_VERSION)
// reports it, and whether the plugin supports it. The plugin's declarations
// (hd_api.hpp) were checked against the 3.30 headers; docs/phantom.md says,
// per release, what is confirmed and what is not.
#include <string>

namespace haptic::plugins::phantom {

struct HdRelease {
  int major = 0;
  int minor = 0;  // in the headers' two-digit form (HD_VERSION_MINOR_NUMBER): 3.3 and 3.30 are 30
  std::string text() const;  // "3.30"
};

enum class HdSupport {
  supported,    // 3.00 to 3.3x: the headers the plugin was written against
  unconfirmed,  // 3.4x, 3.5x: accepted with a warning, their headers unchecked
  refused,
};

// Reads "3.30", "3.3", "3.30.0", "3.4.0" (optionally after a word such as
// "OpenHaptics "); false for anything else, null included.
bool parse_hd_release(const char* text, HdRelease& out);

HdSupport hd_support(const HdRelease& r);

// The releases the plugin runs on, for messages.
const char* hd_supported_releases();

// `text` fit for a message: at most 64 characters, anything but printable
// ASCII as '?', "(null)" for null.
std::string printable_hd_string(const char* text);

}  // namespace haptic::plugins::phantom
