// The DHD functions, as the vendor's header declares them.
#include <cmath>

#include "standin_device.hpp"

namespace standin {
int last_error();
}

using standin::Standin;
using standin::SimDevice;

namespace {

std::unique_lock<std::recursive_mutex> lock() {
  return std::unique_lock<std::recursive_mutex>(Standin::instance().mutex);
}

int open_index(Standin& s, int index) {
  SimDevice& d = s.devices[index];
  if (d.open) {
    standin::set_error(DHD_ERROR_DEVICE_IN_USE);
    return -1;
  }
  d.open = true;
  d.forces_enabled = false;
  s.default_id = index;
  standin::set_error(DHD_NO_ERROR);
  return index;
}

// The backend's state in the DHD frame (engine x right, y up, z toward the
// user -> DHD x toward the operator, y right, z up).
void backend_state(Standin& s, SimDevice& d) {
  haptic::DeviceState state;
  if (!s.backend->read(state)) return;
  const auto& p = state.position_m;
  const auto& v = state.velocity_m_per_s;
  d.position_m = {p.z(), p.x(), p.y()};
  d.velocity_m_s = {v.z(), v.x(), v.y()};
}

}  // namespace

extern "C" {

int dhdGetDeviceCount(void) {
  const auto l = lock();
  return Standin::instance().count;
}

int dhdOpen(void) {
  const auto l = lock();
  auto& s = Standin::instance();
  for (int i = 0; i < s.count; ++i)
    if (!s.devices[i].open) return open_index(s, i);
  standin::set_error(s.count == 0 ? DHD_ERROR_NO_DEVICE_FOUND : DHD_ERROR_DEVICE_IN_USE);
  return -1;
}

int dhdOpenID(char ID) {
  const auto l = lock();
  auto& s = Standin::instance();
  if (ID < 0 || ID >= s.count) {
    standin::set_error(DHD_ERROR_INVALID_INDEX);
    return -1;
  }
  return open_index(s, ID);
}

int dhdOpenSerial(int serial) {
  const auto l = lock();
  auto& s = Standin::instance();
  for (int i = 0; i < s.count; ++i)
    if (s.devices[i].serial == serial) return open_index(s, i);
  standin::set_error(DHD_ERROR_NO_DEVICE_FOUND);
  return -1;
}

int dhdClose(char ID) {
  const auto l = lock();
  SimDevice* d = Standin::instance().resolve(ID);
  if (!d) return -1;
  d->open = false;
  d->forces_enabled = false;
  d->output_N = {0, 0, 0};
  return 0;
}

int dhdGetSerialNumber(unsigned short* sn, char ID) {
  const auto l = lock();
  SimDevice* d = Standin::instance().resolve(ID);
  if (!d) return -1;
  *sn = static_cast<unsigned short>(d->serial);
  return 0;
}

int dhdGetSystemType(char ID) {
  const auto l = lock();
  SimDevice* d = Standin::instance().resolve(ID);
  return d ? d->type : -1;
}

const char* dhdGetSystemName(char ID) {
  const auto l = lock();
  SimDevice* d = Standin::instance().resolve(ID);
  return d ? d->name.c_str() : nullptr;
}

bool dhdHasWrist(char ID) {
  const auto l = lock();
  SimDevice* d = Standin::instance().resolve(ID);
  return d && d->has_wrist;
}

int dhdEnableForce(unsigned char val, char ID) {
  const auto l = lock();
  SimDevice* d = Standin::instance().resolve(ID);
  if (!d) return -1;
  if (d->lost) {
    standin::set_error(DHD_ERROR_COM);
    return -1;
  }
  d->forces_enabled = val == DHD_ON;
  if (d->forces_enabled) d->force_off_cause = DHD_FORCEOFF_NONE;
  if (!d->forces_enabled) d->output_N = {0, 0, 0};
  return 0;
}

int dhdGetPosition(double* px, double* py, double* pz, char ID) {
  const auto l = lock();
  auto& s = Standin::instance();
  SimDevice* d = s.resolve(ID);
  if (!d || !s.alive(*d)) return -1;
  if (s.backend && d == &s.devices[0]) backend_state(s, *d);
  *px = d->position_m[0];
  *py = d->position_m[1];
  *pz = d->position_m[2];
  return 0;
}

int dhdGetLinearVelocity(double* vx, double* vy, double* vz, char ID) {
  const auto l = lock();
  auto& s = Standin::instance();
  SimDevice* d = s.resolve(ID);
  if (!d) return -1;
  if (d->lost) {
    standin::set_error(DHD_ERROR_COM);
    return -1;
  }
  *vx = d->velocity_m_s[0];
  *vy = d->velocity_m_s[1];
  *vz = d->velocity_m_s[2];
  return 0;
}

int dhdSetForce(double fx, double fy, double fz, char ID) {
  const auto l = lock();
  auto& s = Standin::instance();
  SimDevice* d = s.resolve(ID);
  if (!d || !s.alive(*d)) return -1;
  ++d->set_force_calls;
  d->commanded_N = {fx, fy, fz};
  if (d->fail_next_set_force != DHD_NO_ERROR) {
    standin::set_error(d->fail_next_set_force);
    d->fail_next_set_force = DHD_NO_ERROR;
    return -1;
  }
  // The SDK keeps the force below its limit (dhdSetMaxForce / dhdGetMaxForce).
  double scale = 1.0;
  const double norm = std::sqrt(fx * fx + fy * fy + fz * fz);
  if (d->max_force_N > 0.0 && norm > d->max_force_N) {
    ++d->exceeded_calls;
    scale = d->max_force_N / norm;
  }
  const bool on = d->forces_enabled && d->force_off_cause == DHD_FORCEOFF_NONE;
  d->output_N = on ? std::array<double, 3>{fx * scale, fy * scale, fz * scale}
                   : std::array<double, 3>{0, 0, 0};
  if (s.backend && d == &s.devices[0] && on) {
    // DHD frame -> engine frame, then one period of the backend's physics
    // (a servo period is one force command while forces are on).
    s.backend->write(Eigen::Vector3d(d->output_N[1], d->output_N[2], d->output_N[0]));
    if (haptic::Simulation* simulation = s.backend->simulation()) simulation->advance(s.backend_period_s);
  }
  standin::set_error(DHD_NO_ERROR);
  return d->saturated ? DHD_MOTOR_SATURATED : 0;
}

unsigned int dhdGetButtonMask(char ID) {
  const auto l = lock();
  SimDevice* d = Standin::instance().resolve(ID);
  return d ? d->buttons : 0u;
}

int dhdGetStatus(int status[], char ID) {
  const auto l = lock();
  auto& s = Standin::instance();
  SimDevice* d = s.resolve(ID);
  if (!d) return -1;
  if (d->lost) {
    standin::set_error(DHD_ERROR_COM);
    return -1;
  }
  // The whole of the release's array, as the SDK writes it: a caller's
  // buffer sized for an older release is overrun here.
  for (int i = 0; i < s.release.status_entries; ++i) status[i] = 0;
  status[DHD_STATUS_POWER] = 1;
  status[DHD_STATUS_CONNECTED] = 1;
  status[DHD_STATUS_FORCE] = d->forces_enabled && d->force_off_cause == DHD_FORCEOFF_NONE;
  status[DHD_STATUS_FORCEOFFCAUSE] = d->force_off_cause;
  if (s.release.status_entries > DHD_STATUS_AXISCHECKED) status[DHD_STATUS_AXISCHECKED] = 1;
  return 0;
}

#ifndef STANDIN_DHD_LEGACY
double dhdGetMaxForce(char ID) {
  const auto l = lock();
  SimDevice* d = Standin::instance().resolve(ID);
  return d ? d->max_force_N : -1.0;
}
#endif

#ifndef STANDIN_OMIT_SET_WATCHDOG
int dhdSetWatchdog(unsigned char val, char ID) {
  const auto l = lock();
  auto& s = Standin::instance();
  SimDevice* d = s.resolve(ID);
  if (!d) return -1;
  if (!s.expert_mode) {  // an expert-section call, in every release
    ++s.watchdog_refusals;
    standin::set_error(DHD_ERROR_EXPERT_MODE_DISABLED);
    return -1;
  }
  d->watchdog = val;
  return 0;
}
#endif

int dhdEnableExpertMode(void) {
  const auto l = lock();
  auto& s = Standin::instance();
  s.expert_mode = true;
  const int code = s.fail_expert_mode;
  s.fail_expert_mode = DHD_NO_ERROR;
  standin::set_error(code);
  return code == DHD_NO_ERROR ? 0 : -1;
}

int dhdDisableExpertMode(void) {
  const auto l = lock();
  Standin::instance().expert_mode = false;
  standin::set_error(DHD_NO_ERROR);
  return 0;
}

void dhdGetSDKVersion(int* major, int* minor, int* release, int* revision) {
  const auto l = lock();
  const auto& r = Standin::instance().release;
  *major = r.major;
  *minor = r.minor;
  *release = r.release;
  *revision = r.revision;
}

int dhdErrorGetLast(void) { return standin::last_error(); }

const char* dhdErrorGetStr(int error) {
  const auto l = lock();
  if (error < 0 || error > Standin::instance().release.last_error) return "undocumented error (stand-in)";
  switch (error) {
    case DHD_NO_ERROR: return "no error (stand-in)";
    case DHD_ERROR_COM: return "communication error between the host and the device (stand-in)";
    case DHD_ERROR_NO_DEVICE_FOUND: return "no compatible device found (stand-in)";
    case DHD_ERROR_TIMEOUT: return "timeout (stand-in)";
    case DHD_ERROR_EXPERT_MODE_DISABLED: return "expert mode disabled (stand-in)";
    case DHD_ERROR_INVALID_INDEX: return "invalid index (stand-in)";
    case DHD_ERROR_DEVICE_IN_USE: return "device in use (stand-in)";
    case DHD_ERROR_NO_REGULATION: return "no regulation (stand-in)";
    default: return "error (stand-in)";
  }
}

}  // extern "C"
