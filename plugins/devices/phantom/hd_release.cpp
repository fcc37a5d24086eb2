#include "hd_release.hpp"

#include <cctype>
#include <cstdio>

namespace haptic::plugins::phantom {
namespace {

bool digit(char c) { return c >= '0' && c <= '9'; }

// Reads 1 to `max_digits` digits at `p` into `value`; advances `p`.
bool number(const char*& p, int max_digits, int& value, int& digits) {
  value = 0;
  digits = 0;
  while (digit(*p)) {
    if (++digits > max_digits) return false;
    value = value * 10 + (*p++ - '0');
  }
  return digits > 0;
}

}  // namespace

std::string HdRelease::text() const {
  char out[16];
  std::snprintf(out, sizeof out, "%d.%02d", major, minor);
  return out;
}

bool parse_hd_release(const char* text, HdRelease& out) {
  if (!text) return false;
  const char* p = text;
  // A leading word ("OpenHaptics "), letters and spaces only.
  for (int n = 0; *p && !digit(*p); ++p, ++n)
    if (n >= 32 || !(std::isalpha(static_cast<unsigned char>(*p)) || *p == ' ')) return false;
  int major = 0, minor = 0, digits = 0, ignored = 0;
  if (!number(p, 2, major, digits) || *p++ != '.' || !number(p, 2, minor, digits)) return false;
  if (digits == 1) minor *= 10;  // "3.3" is the headers' 3.30
  while (*p == '.')  // a build number: "3.30.0"
    if (!number(++p, 6, ignored, digits)) return false;
  if (*p != '\0' && *p != ' ') return false;
  out.major = major;
  out.minor = minor;
  return true;
}

HdSupport hd_support(const HdRelease& r) {
  if (r.major != 3) return HdSupport::refused;
  if (r.minor < 40) return HdSupport::supported;
  if (r.minor < 60) return HdSupport::unconfirmed;
  return HdSupport::refused;
}

const char* hd_supported_releases() {
  return "OpenHaptics 3.00 to 3.3x (the plugin's declarations are checked against the 3.30 "
         "headers), and 3.4x and 3.5x with a warning (their headers are not checked)";
}

std::string printable_hd_string(const char* text) {
  if (!text) return "(null)";
  std::string out;
  for (const char* p = text; *p && out.size() < 64; ++p)
    out += (*p >= 0x20 && *p < 0x7f) ? *p : '?';
  return out;
}

}  // namespace haptic::plugins::phantom
