#include "haptic/engine.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "haptic/errors.hpp"
#include "haptic/recorded_input.hpp"
#include "haptic/simulation.hpp"

namespace haptic {
namespace {
constexpr std::size_t kMaxSignals = 64;  // per component, in record_row()

const char* const kEngineColumns[] = {
    "time_s",      "x_m",         "y_m",         "z_m",          "vx_m_per_s",  "vy_m_per_s",
    "vz_m_per_s",  "fx_cmd_N",    "fy_cmd_N",    "fz_cmd_N",     "fx_N",        "fy_N",
    "fz_N",        "penetration_m", "contact",   "contacts",     "proxy_x_m",   "proxy_y_m",
    "proxy_z_m",
};
constexpr std::size_t kEngineColumnCount = std::size(kEngineColumns);
constexpr std::size_t kFaultBytes = 512;  // longer reasons are cut
}  // namespace

Engine::Engine(std::unique_ptr<Device> device, std::unique_ptr<CollisionBackend> collision,
               std::unique_ptr<Stabilizer> stabilizer, EngineOptions options)
    : device_(std::move(device)),
      collision_(std::move(collision)),
      stabilizer_(std::move(stabilizer)),
      options_(options),
      safety_(device_ ? device_->info() : DeviceInfo{}, options.safety),
      friction_(device_ ? device_->info() : DeviceInfo{}) {
  if (!device_ || !collision_ || !stabilizer_)
    throw Error("engine: a device, a collision backend and a stabilizer are all required");
  contacts_.resize(std::max<std::size_t>(1, std::min(options_.max_contacts, collision_->capacity())));
  device_signal_count_ = std::min(kMaxSignals, device_->signal_names().size());
  fault_.reserve(kFaultBytes);  // so that a fault in the tick does not allocate
  stabilizer_signal_count_ = std::min(kMaxSignals, stabilizer_->signal_names().size());
}

Engine::~Engine() { stop(); }

void Engine::start() {
  if (started_) return;
  device_->open();
  try {
    device_->enable_forces();
  } catch (...) {
    device_->close();
    throw;
  }
  // The device may only know its real limits once open (the Phantom reads
  // them from the HD, the rate it accepted): safety and friction take them from there.
  safety_ = SafetyFilter(device_->info(), options_.safety);
  friction_ = SurfaceFriction(device_->info());
  started_ = true;
  forces_off_ = false;
  stopped_ = false;
}

void Engine::zero_and_disable() noexcept {
  try {
    device_->write(Eigen::Vector3d::Zero());
  } catch (...) {
  }
  if (!forces_off_) device_->disable_forces();
  forces_off_ = true;
}

void Engine::stop() noexcept {
  if (!started_ || stopped_) return;
  zero_and_disable();
  device_->close();
  stopped_ = true;
}

void Engine::fail(const char* component, const char* message) noexcept {
  // Zero force and forces off at once; closing the device waits for stop()
  // on the application's thread (a fault may be raised on the device's own
  // scheduler thread, which must not close the device under itself).
  zero_and_disable();
  safety_.trip(component);
  if (!fault_.empty()) return;
  char text[kFaultBytes];
  std::snprintf(text, sizeof text, "%s: %s", component, message ? message : "");
  fault_.assign(text);  // within the reserved capacity
}

void Engine::emergency_stop(const char* reason) noexcept {
  if (!running()) return;
  fail("emergency stop", reason ? reason : "requested");
}

bool Engine::tick(double period_s) noexcept {
  if (!running()) return false;
  // Plugins should not throw in the tick; one that does is stopped here with
  // zero force and its exception named, instead of terminating the process.
  const char* stage = "device";
  try {
    DeviceState state;
    if (!device_->read(state)) {
      const RecordedInput* input = device_->recorded_input();
      if (input && input->input_ended()) zero_and_disable();  // the recording is over: not a fault
      else fail("device", device_->last_error().c_str());
      return false;
    }
    if (!state.position_m.allFinite() || !state.velocity_m_per_s.allFinite()) {
      fail("device", "non-finite position or velocity (NaN or Inf) read from the device");
      return false;
    }
    // A device whose time stamp stops advancing is stuck (a hung driver, a
    // frozen USB link): its position can no longer be trusted.
    if (state.time_s > last_.device.time_s || last_.device.time_s == 0.0) {
      stuck_ticks_ = 0;
    } else if (++stuck_ticks_ >= options_.stuck_ticks) {
      char why[96];
      std::snprintf(why, sizeof why, "stuck: its time stamp has not advanced for %zu ticks", stuck_ticks_);
      fail("device", why);
      return false;
    }

    stage = "collision";
    const std::size_t n = collision_->query(state.position_m, contacts_);
    TickInput in;
    in.period_s = period_s;
    in.time_s = last_.time_s + period_s;
    in.device = &state;
    in.contacts = std::span<const Contact>(contacts_.data(), n);
    in.previous_force_N = last_.applied_force_N;

    stage = "stabilizer";
    Eigen::Vector3d force = stabilizer_->compute(in);
    if (blending_from_) {
      // Cross-fade the old stabilizer out and the new one in (HAPI-style blended swap).
      const Eigen::Vector3d old_force = blending_from_->compute(in);
      blend_elapsed_s_ += period_s;
      const double w = options_.swap_blend_s > 0
                           ? std::clamp(blend_elapsed_s_ / options_.swap_blend_s, 0.0, 1.0)
                           : 1.0;
      force = (1.0 - w) * old_force + w * force;
      if (w >= 1.0) retired_ = std::move(blending_from_);
    }
    force += friction_.update(state.position_m, in.contacts, force);
    const Eigen::Vector3d applied = safety_.filter(force, period_s, state.position_m);
    if (safety_.faulted()) {
      fail("safety", safety_.fault_reason());
      return false;
    }
    stage = "device";
    if (!device_->write(applied)) {
      fail("device", device_->last_error().c_str());
      return false;
    }

    last_.time_s = in.time_s;
    last_.device = state;
    last_.proxy_m = collision_->proxy_position();
    last_.commanded_force_N = force;
    last_.applied_force_N = applied;
    last_.contact_count = n;
    double depth = 0.0;
    for (std::size_t i = 0; i < n; ++i) depth = std::max(depth, contacts_[i].depth_m);
    last_.penetration_m = depth;
    return true;
  } catch (const std::exception& e) {
    char why[kFaultBytes];
    std::snprintf(why, sizeof why, "threw in the servo tick: %s", e.what());
    fail(stage, why);
  } catch (...) {
    fail(stage, "threw in the servo tick (not a std::exception)");
  }
  return false;
}

std::unique_ptr<Stabilizer> Engine::swap_stabilizer(std::unique_ptr<Stabilizer> next) noexcept {
  if (!next) return nullptr;
  std::unique_ptr<Stabilizer> released;
  if (blending_from_) released = std::move(blending_from_);  // a swap during a blend drops the oldest
  blending_from_ = std::move(stabilizer_);
  stabilizer_ = std::move(next);
  blend_elapsed_s_ = 0.0;
  if (options_.swap_blend_s <= 0.0) retired_ = std::move(blending_from_);
  return released;
}

std::unique_ptr<Stabilizer> Engine::take_retired() noexcept { return std::move(retired_); }

void Engine::reset(std::uint64_t seed) {
  if (Simulation* simulation = device_->simulation()) simulation->reset(seed);
  collision_->reset();
  friction_.reset();
  stabilizer_->reset();
  if (blending_from_) retired_ = std::move(blending_from_);
  safety_.reset();
  last_ = TickRecord{};
  stuck_ticks_ = 0;
  fault_.clear();
}

std::vector<std::string> Engine::record_columns() const {
  std::vector<std::string> columns(std::begin(kEngineColumns), std::end(kEngineColumns));
  const auto& device_names = device_->signal_names();
  for (std::size_t i = 0; i < device_signal_count_; ++i) columns.push_back("device." + device_names[i]);
  const auto& stabilizer_names = stabilizer_->signal_names();
  for (std::size_t i = 0; i < stabilizer_signal_count_; ++i)
    columns.push_back("stabilizer." + stabilizer_names[i]);
  return columns;
}

void Engine::record_row(std::span<double> row) const noexcept {
  const std::size_t needed = kEngineColumnCount + device_signal_count_ + stabilizer_signal_count_;
  if (row.size() < needed) return;
  const TickRecord& r = last_;
  const double values[kEngineColumnCount] = {
      r.time_s,
      r.device.position_m.x(), r.device.position_m.y(), r.device.position_m.z(),
      r.device.velocity_m_per_s.x(), r.device.velocity_m_per_s.y(), r.device.velocity_m_per_s.z(),
      r.commanded_force_N.x(), r.commanded_force_N.y(), r.commanded_force_N.z(),
      r.applied_force_N.x(), r.applied_force_N.y(), r.applied_force_N.z(),
      r.penetration_m, r.contact_count > 0 ? 1.0 : 0.0, static_cast<double>(r.contact_count),
      r.proxy_m.x(), r.proxy_m.y(), r.proxy_m.z(),
  };
  std::copy(std::begin(values), std::end(values), row.begin());
  device_->read_signals(row.subspan(kEngineColumnCount, device_signal_count_));
  // After a swap to a stabilizer with other signals, its columns read NaN.
  auto stabilizer_part = row.subspan(kEngineColumnCount + device_signal_count_, stabilizer_signal_count_);
  if (stabilizer_->signal_names().size() == stabilizer_signal_count_) {
    stabilizer_->read_signals(stabilizer_part);
  } else {
    std::fill(stabilizer_part.begin(), stabilizer_part.end(), std::numeric_limits<double>::quiet_NaN());
  }
}

}  // namespace haptic
