#pragma once
// Small, exact components for engine tests: a 1-D kinematic device, a floor
// at y = 0 and a spring stabilizer, so every number has a closed form.
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "haptic/collision.hpp"
#include "haptic/device.hpp"
#include "haptic/simulation.hpp"
#include "haptic/stabilizer.hpp"

namespace haptic::test {

// Moves at a constant velocity along y, ignoring the force; remembers the
// force it was given. Can be told to report NaN or a read fault.
class ScriptedDevice final : public Device, public Simulation {
 public:
  explicit ScriptedDevice(double y0 = 0.001, double vy = -0.01) : y0_(y0), vy_(vy) {
    info_.model = "scripted";
    info_.rate_hz = 1000.0;
    info_.max_force_N = 8.5;
    info_.continuous_force_N = 1e9;
    info_.damping_N_s_per_m = 0.5;
    names_ = {"true_y_m", "last_force_y_N"};
  }
  const DeviceInfo& info() const override { return info_; }
  void open() override { ++opened; }
  void enable_forces() override { ++enabled; }
  void disable_forces() noexcept override { ++disabled; }
  void close() noexcept override { ++closed; }
  bool read(DeviceState& out) noexcept override {
    if (fail_read) return false;
    out.position_m = {0.0, y(), 0.0};
    if (nan_at_tick >= 0 && reads == nan_at_tick) out.position_m.y() = std::nan("");
    out.velocity_m_per_s = {0.0, vy_, 0.0};
    out.time_s = t_;
    ++reads;
    return true;
  }
  bool write(const Eigen::Vector3d& f) noexcept override {
    last_force = f;
    ++writes;
    // Fault injection: a slow write makes the servo loop overrun.
    if (writes >= slow_from && writes < slow_until)
      std::this_thread::sleep_for(std::chrono::microseconds(slow_write_us));
    return true;
  }
  std::string last_error() const override { return "encoder cable unplugged"; }
  Simulation* simulation() noexcept override { return this; }
  void advance(double dt) noexcept override {
    if (!freeze_time) t_ += dt;
  }
  void reset(std::uint64_t) override { t_ = 0; reads = 0; }
  const std::vector<std::string>& signal_names() const override { return names_; }
  void read_signals(std::span<double> out) const noexcept override {
    if (out.size() >= 2) { out[0] = y(); out[1] = last_force.y(); }
  }
  double y() const { return y0_ + vy_ * t_; }

  Eigen::Vector3d last_force = Eigen::Vector3d::Constant(std::nan(""));
  int opened = 0, enabled = 0, disabled = 0, closed = 0, writes = 0, reads = 0;
  int nan_at_tick = -1;
  bool fail_read = false;
  bool freeze_time = false;  // a stuck device: its time stamp stops
  int slow_from = -1, slow_until = -1, slow_write_us = 0;

 private:
  DeviceInfo info_;
  std::vector<std::string> names_;
  double y0_, vy_, t_ = 0.0;
};

class FloorCollision final : public CollisionBackend {
 public:
  explicit FloorCollision(double stiffness) { material_.stiffness_N_per_m = stiffness; }
  std::size_t capacity() const override { return 4; }
  std::size_t query(const Eigen::Vector3d& hip, std::span<Contact> out) noexcept override {
    proxy_ = {hip.x(), std::max(0.0, hip.y()), hip.z()};
    if (hip.y() >= 0 || out.empty()) return 0;
    out[0] = Contact{0, proxy_, Eigen::Vector3d::UnitY(), -hip.y(), material_};
    return 1;
  }
  Eigen::Vector3d proxy_position() const override { return proxy_; }
  void reset() override { proxy_.setZero(); }
  void set_material(std::size_t, const Material& m) noexcept override { material_ = m; }

 private:
  Material material_;
  Eigen::Vector3d proxy_ = Eigen::Vector3d::Zero();
};

// f = gain * K * depth along the normal; optionally NaN.
class SpringStabilizer final : public Stabilizer {
 public:
  explicit SpringStabilizer(double gain = 1.0) : gain_(gain) { names_ = {"last_depth_m"}; }
  Eigen::Vector3d compute(const TickInput& in) override {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    depth_ = 0;
    for (const auto& c : in.contacts) {
      f += gain_ * c.material.stiffness_N_per_m * c.depth_m * c.normal_world;
      depth_ = c.depth_m;
    }
    if (produce_nan) f.x() = std::numeric_limits<double>::quiet_NaN();
    if (throw_at_call >= 0 && calls_++ == throw_at_call) throw std::runtime_error("boom");
    return f;
  }
  void reset() override { depth_ = 0; }
  const std::vector<std::string>& signal_names() const override { return names_; }
  void read_signals(std::span<double> out) const noexcept override {
    if (!out.empty()) out[0] = depth_;
  }
  bool produce_nan = false;
  int throw_at_call = -1;  // a plugin that throws in its tick

 private:
  int calls_ = 0;
  double gain_;
  double depth_ = 0;
  std::vector<std::string> names_;
};

}  // namespace haptic::test
