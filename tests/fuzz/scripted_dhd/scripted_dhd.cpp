// The scripted libdhd.so (see scripted_dhd.h). Single-threaded: the
// forcedimension plugin has no scheduler, the harness's engine ticks call in.
#include "scripted_dhd.h"

#include <array>
#include <climits>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "script_reader.hpp"
#include "scripted_frame.h"
#include "standin_dhd.h"

namespace {

using haptic::fuzz::Pick;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::array<double, 10> kOddDoubles = {kNaN, kInf, -kInf, 0.0, -0.0, 1e300, -1e300, 4.9e-324, -1.0, 1e6};
constexpr std::array<int, 10> kOddInts = {-1, 0, 1, 2, 7, 127, -128, 255, INT_MIN, INT_MAX};
// Codes of every release, one no release has, and nonsense.
constexpr std::array<int, 8> kErrorCodes = {DHD_ERROR_COM, DHD_ERROR_TIMEOUT, DHD_ERROR_EXPERT_MODE_DISABLED,
                                            DHD_ERROR_INVALID_INDEX, DHD_ERROR_NO_REGULATION, 23, -1, INT_MAX};

struct Version {
  int major, minor, release, revision;
};
// dhdGetSDKVersion of a healthy device: the one its control byte picks.
constexpr std::array<Version, 10> kReleases = {{{3, 17, 5, 0}, {3, 10, 0, 0}, {3, 11, 1, 0}, {3, 14, 0, 0},
                                                {3, 5, 1, 0}, {3, 7, 1, 0}, {3, 9, 1, 0}, {3, 18, 0, 0},
                                                {4, 0, 0, 0}, {2, 30, 0, 0}}};

// How many ints dhdGetStatus writes for a release: its header's
// DHD_MAX_STATUS, or far more than any for one no header describes.
int status_entries(const Version& v) {
  if (v.major != 3 || v.minor < 0 || v.minor > 17) return 64;
  if (v.minor < 7) return 15;
  return v.minor < 11 ? 16 : 17;
}

struct Dhd {
  haptic::fuzz::ScriptReader in;
  bool open = false;
  int id = -1;
  bool forces = false;
  bool expert_left = false;
  int status_entries = 17;
  unsigned long long frames = 0;
  bool in_frame = false;
  ScriptedFrame frame{};  // the current servo frame's
  std::string misuse;

  void misused(const std::string& what) {
    if (misuse.empty()) misuse = what;
  }
  // A call on a device: open, and with the ID dhdOpen* returned (or -1).
  void check_device(char id_given, const char* function) {
    if (!open) misused(std::string(function) + " on a device that is not open");
    else if (id_given != -1 && id_given != static_cast<char>(id))
      misused(std::string(function) + " with an ID dhdOpen did not return");
  }
  void poison() {
    if (in_frame && !frame.force_set) frame.poisoned = 1;
  }

  int result() { return in.answer(0, kOddInts); }  // a call's return code
  int integer(int nominal) { return in.answer(nominal, kOddInts); }
  double number(double nominal) { return in.answer(nominal, kOddDoubles); }
  int open_device() {
    const int got = integer(0);
    if (got >= 0) {
      if (open) misused("a device opened twice");
      open = true;
      id = got;
    }
    return got;
  }
  int vector3(double* x, double* y, double* z, char id_given, const char* function, const double nominal[3]) {
    check_device(id_given, function);
    double v[3];
    for (int i = 0; i < 3; ++i) v[i] = number(nominal[i]);
    const int r = result();
    *x = v[0];
    *y = v[1];
    *z = v[2];
    if (r < 0 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) poison();
    return r;
  }
};

Dhd& dhd() {
  static Dhd* instance = new Dhd;  // never destroyed: the plugin may call in at exit
  return *instance;
}

}  // namespace

extern "C" {

void scripted_dhd_begin(const uint8_t* script, size_t size) {
  Dhd& d = dhd();
  d = Dhd{};
  if (size > 0) d.in.reset(script, size);
}

void scripted_dhd_begin_frame(void) {
  Dhd& d = dhd();
  if (d.in_frame) ++d.frames;
  d.in_frame = true;
  d.frame = ScriptedFrame{};
}

void scripted_dhd_report(ScriptedDhdReport* out) {
  const Dhd& d = dhd();
  *out = ScriptedDhdReport{};
  out->device_open = d.open;
  out->forces_enabled = d.forces;
  out->expert_mode_left = d.expert_left;
  out->frame = d.frame;
  std::snprintf(out->misuse, sizeof out->misuse, "%s", d.misuse.c_str());
}

void dhdGetSDKVersion(int* major, int* minor, int* release, int* revision) {
  Dhd& d = dhd();
  Version v = kReleases[0];
  switch (d.in.pick()) {
    case Pick::nominal: v = kReleases[d.in.control() % kReleases.size()]; break;
    case Pick::special:
      v = {d.in.special(kOddInts), d.in.special(kOddInts), d.in.special(kOddInts), d.in.special(kOddInts)};
      break;
    case Pick::raw: v = {d.in.raw<int>(), d.in.raw<int>(), d.in.raw<int>(), d.in.raw<int>()}; break;
  }
  d.status_entries = status_entries(v);
  *major = v.major;
  *minor = v.minor;
  *release = v.release;
  *revision = v.revision;
}

int dhdGetDeviceCount(void) { return dhd().integer(1); }
int dhdOpen(void) { return dhd().open_device(); }
int dhdOpenID(char) { return dhd().open_device(); }
int dhdOpenSerial(int) { return dhd().open_device(); }

int dhdClose(char ID) {
  Dhd& d = dhd();
  d.check_device(ID, "dhdClose");
  d.open = false;
  d.forces = false;
  return d.result();
}

int dhdGetSerialNumber(unsigned short* sn, char ID) {
  Dhd& d = dhd();
  d.check_device(ID, "dhdGetSerialNumber");
  *sn = static_cast<unsigned short>(d.integer(11001));
  return d.result();
}

int dhdGetSystemType(char ID) {
  dhd().check_device(ID, "dhdGetSystemType");
  return dhd().integer(DHD_DEVICE_OMEGA3);
}

const char* dhdGetSystemName(char ID) {
  static constexpr const char* kName[] = {"omega.3"};
  dhd().check_device(ID, "dhdGetSystemName");
  return dhd().in.text(kName);
}

bool dhdHasWrist(char ID) {
  dhd().check_device(ID, "dhdHasWrist");
  return dhd().in.pick() != Pick::nominal && (dhd().in.byte() & 1);
}

int dhdEnableForce(unsigned char val, char ID) {
  Dhd& d = dhd();
  d.check_device(ID, "dhdEnableForce");
  const int r = d.result();
  if (r >= 0) d.forces = val == DHD_ON;
  if (val != DHD_ON) d.forces = false;  // an off that failed still counts as asked
  return r;
}

// The tip moves down 0.01 mm per frame from 1 mm above the scene's floor
// (DHD z is the engine's y), through it.
int dhdGetPosition(double* px, double* py, double* pz, char ID) {
  Dhd& d = dhd();
  const double nominal[3] = {0.0, 0.0, 1e-3 - 1e-5 * static_cast<double>(d.frames)};
  const int r = d.vector3(px, py, pz, ID, "dhdGetPosition", nominal);
  if (d.in_frame && !d.frame.force_set) {
    d.frame.position[0] = *px;
    d.frame.position[1] = *py;
    d.frame.position[2] = *pz;
  }
  return r;
}

int dhdGetLinearVelocity(double* vx, double* vy, double* vz, char ID) {
  const double nominal[3] = {0.0, 0.0, -1e-2};
  return dhd().vector3(vx, vy, vz, ID, "dhdGetLinearVelocity", nominal);
}

int dhdSetForce(double fx, double fy, double fz, char ID) {
  Dhd& d = dhd();
  d.check_device(ID, "dhdSetForce");
  if (d.in_frame) {
    d.frame.force[0] = fx;
    d.frame.force[1] = fy;
    d.frame.force[2] = fz;
    d.frame.force_set = 1;
  }
  return d.result();
}

unsigned int dhdGetButtonMask(char ID) {
  dhd().check_device(ID, "dhdGetButtonMask");
  return static_cast<unsigned int>(dhd().integer(0));
}

int dhdGetStatus(int status[], char ID) {
  Dhd& d = dhd();
  d.check_device(ID, "dhdGetStatus");
  const int r = d.result();
  if (r < 0) {
    d.poison();
    return r;
  }
  // The release's whole array, however large the caller's buffer.
  const Pick how = d.in.pick();
  for (int i = 0; i < d.status_entries; ++i) {
    int v = 0;
    if (i == DHD_STATUS_POWER || i == DHD_STATUS_CONNECTED) v = 1;
    if (i == DHD_STATUS_FORCE) v = d.forces ? 1 : 0;
    if (how == Pick::special) v = d.in.special(kOddInts);
    if (how == Pick::raw) v = d.in.raw<int>();
    status[i] = v;
  }
  if (status[DHD_STATUS_FORCE] == 0) d.poison();
  return r;
}

double dhdGetMaxForce(char ID) {
  dhd().check_device(ID, "dhdGetMaxForce");
  return dhd().number(12.0);
}

int dhdSetWatchdog(unsigned char, char ID) {
  Dhd& d = dhd();
  d.check_device(ID, "dhdSetWatchdog");
  if (!d.expert_left) d.misused("dhdSetWatchdog outside expert mode (every release refuses it)");
  return d.result();
}

int dhdEnableExpertMode(void) {
  dhd().expert_left = true;
  return dhd().result();
}

int dhdDisableExpertMode(void) {
  dhd().expert_left = false;
  return dhd().result();
}

int dhdErrorGetLast(void) { return dhd().in.answer(DHD_ERROR_COM, kErrorCodes); }

const char* dhdErrorGetStr(int) {
  static constexpr const char* kText[] = {"scripted DHD error"};
  return dhd().in.text(kText);
}

}  // extern "C"
