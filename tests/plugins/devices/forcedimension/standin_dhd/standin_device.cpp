#include "standin_device.hpp"

#include <cstdio>
#include <cstdlib>

namespace standin {
namespace {
// The DHD keeps its last error per thread. Static TLS (initial-exec), not
// the dynamic TLS a dlopened library gets by default: the ASan runtime of
// gcc 12 mis-tracks dynamic TLS blocks on glibc 2.36 and LeakSanitizer can
// crash scanning them at exit ("Tracer caught signal 11", depending on the
// memory layout).
__attribute__((tls_model("initial-exec"))) thread_local int t_last_error = DHD_NO_ERROR;
}

void set_error(int code) { t_last_error = code; }
int last_error() { return t_last_error; }

Standin& Standin::instance() {
  static Standin s;
  return s;
}

void Standin::reset() {
  count = 1;
  default_id = -1;
  backend = nullptr;
  backend_period_s = 1e-3;
  for (int i = 0; i < kMaxDevices; ++i) {
    devices[i] = SimDevice{};
    devices[i].serial = 11001 + i;
  }
  expert_mode = false;
  fail_expert_mode = DHD_NO_ERROR;
  watchdog_refusals = 0;
  release = default_release();
  // A test set up for a release this build cannot play must not pass by
  // playing another one.
  if (const char* wanted = std::getenv("HAPTIC_STANDIN_DHD_RELEASE"); wanted && *wanted) {
    Release r;
    const bool parsed = parse_release(wanted, r);
    if (!parsed || !playable(r)) {
      const char* why = !parsed           ? "not a release"
                        : r.has_max_force ? "it has dhdGetMaxForce, which this build leaves out"
                                          : "it has no dhdGetMaxForce: use the legacy build";
      std::fprintf(stderr, "stand-in libdhd.so: cannot play HAPTIC_STANDIN_DHD_RELEASE=%s: %s\n", wanted,
                   why);
      std::abort();
    }
    release = r;
  }
  set_error(DHD_NO_ERROR);
}

SimDevice* Standin::resolve(char id) {
  const int index = id == -1 ? default_id : id;
  if (index < 0 || index >= count || !devices[index].open) {
    set_error(DHD_ERROR_INVALID_INDEX);
    return nullptr;
  }
  return &devices[index];
}

bool Standin::alive(SimDevice& d) {
  if (!d.lost && d.lost_after != kNever) {
    if (d.lost_after == 0) {
      d.lost = true;
      d.forces_enabled = false;
      d.output_N = {0, 0, 0};
    } else {
      --d.lost_after;
    }
  }
  if (d.lost) set_error(DHD_ERROR_COM);
  return !d.lost;
}

}  // namespace standin
