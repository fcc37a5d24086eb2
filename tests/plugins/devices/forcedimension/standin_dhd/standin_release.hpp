#pragma once
// The SDK releases the stand-in libdhd.so plays, and how each behaves where
// releases differ: the length of dhdGetStatus' array, dhdGetMaxForce, the
// last error code. Facts from the vendor's dhdc.h of each release (see
// docs/forcedimension.md); restated here, not taken from the plugin, so the
// stand-in can catch a plugin that is wrong about them.
namespace standin {

struct Release {
  int major = 0, minor = 0, release = 0, revision = 0;
  int status_entries = 0;  // DHD_MAX_STATUS of that header; dhdGetStatus writes all of them
  bool has_max_force = false;
  int last_error = 0;      // the highest code of its enum dhd_errors
};

// "3.11.1" or "3.11.1.4321". A release the stand-in has no header facts
// for takes those of the closest older one it has (for refusal tests).
// False when `text` is not a release.
bool parse_release(const char* text, Release& out);

// This build's default: the newest release it can play (see STANDIN_DHD_LEGACY).
Release default_release();

// Whether this build can play `r`: a release without dhdGetMaxForce needs
// the build that leaves that symbol out, and the other way round.
bool playable(const Release& r);

}  // namespace standin
