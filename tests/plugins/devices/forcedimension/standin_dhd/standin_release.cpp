#include "standin_release.hpp"

#include <array>
#include <cstdio>

#include "standin_dhd.h"

namespace standin {
namespace {

// One row per header the facts were read from, oldest first.
constexpr std::array<Release, 5> kHeaders{{
    {3, 5, 1, 0, 15, false, DHD_ERROR_INVALID},
    {3, 7, 1, 0, 16, false, DHD_ERROR_INVALID},
    {3, 10, 0, 0, 16, true, DHD_ERROR_NO_REGULATION},
    {3, 11, 1, 0, 17, true, DHD_ERROR_NO_REGULATION},  // adds DHD_STATUS_AXISCHECKED
    {3, 17, 5, 0, 17, true, DHD_ERROR_NO_REGULATION},
}};

bool older(const Release& a, const Release& b) {
  if (a.major != b.major) return a.major < b.major;
  if (a.minor != b.minor) return a.minor < b.minor;
  return a.release < b.release;
}

#ifdef STANDIN_DHD_LEGACY
constexpr bool kBuildHasMaxForce = false;
#else
constexpr bool kBuildHasMaxForce = true;
#endif

}  // namespace

bool parse_release(const char* text, Release& out) {
  if (!text) return false;
  Release r;
  char tail = 0;
  const int n = std::sscanf(text, "%d.%d.%d.%d%c", &r.major, &r.minor, &r.release, &r.revision, &tail);
  if (n != 3 && n != 4) return false;
  const Release* facts = &kHeaders.front();
  for (const auto& h : kHeaders)
    if (!older(r, h)) facts = &h;
  r.status_entries = facts->status_entries;
  r.has_max_force = facts->has_max_force;
  r.last_error = facts->last_error;
  out = r;
  return true;
}

Release default_release() {
  for (auto it = kHeaders.rbegin(); it != kHeaders.rend(); ++it)
    if (it->has_max_force == kBuildHasMaxForce) return *it;
  return kHeaders.front();
}

bool playable(const Release& r) { return r.has_max_force == kBuildHasMaxForce; }

}  // namespace standin
