#pragma once
// Test support for the stabilizer tests: a device description like the
// seed's Phantom Premium 1.5, a 1-D floor at y = 0 (outward normal +y) that
// turns a scripted penetration sequence into TickInputs by hand, and loading
// a stabilizer by name through the test registry.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/plugin.hpp"
#include "haptic/registry.hpp"
#include "haptic/stabilizer.hpp"
#include "test_paths.hpp"

namespace haptic::test {

// Seed §V-A: 1 kHz, 0.03 mm, b_m = 0.5 N*s/m, 8.5 N peak.
inline DeviceInfo phantom_like() {
  DeviceInfo d;
  d.model = "test phantom-like";
  d.rate_hz = 1000.0;
  d.encoder_resolution_m = 0.03e-3;
  d.damping_N_s_per_m = 0.5;
  d.mass_kg = 0.075;
  d.friction_N = 0.0;
  d.max_force_N = 8.5;
  d.continuous_force_N = 1.4;
  return d;
}

inline std::unique_ptr<Stabilizer> load_stabilizer(const std::string& name, nlohmann::json section,
                                                   const DeviceInfo& device) {
  PluginSection s;
  s.plugin = name;
  s.config = std::move(section);
  s.where = "test.json: stabilizer";
  PluginContext ctx;
  ctx.device = &device;
  return registry().create_stabilizer(s, ctx);
}

// A floor y <= 0 with normal +y: the device at y = -e has penetration e.
class ScriptedWall {
 public:
  explicit ScriptedWall(Material m, double period_s = 1e-3, int object = 0)
      : material_(m), period_(period_s), object_(object) {}

  // The input of the next tick with penetration e (m). A contact is reported
  // when e > 0 (or always with `contact_always`). The device velocity is the
  // backward difference of its position.
  const TickInput& tick(double e_m, const Eigen::Vector3d& previous_force_N = Eigen::Vector3d::Zero(),
                        bool contact_always = false) {
    const Eigen::Vector3d position(0.0, -e_m, 0.0);
    state_.velocity_m_per_s = started_ ? Eigen::Vector3d((position - state_.position_m) / period_)
                                       : Eigen::Vector3d::Zero();
    state_.position_m = position;
    state_.time_s = time_;
    contact_.object = object_;
    contact_.normal_world = Eigen::Vector3d::UnitY();
    contact_.point_world_m = Eigen::Vector3d(0.0, 0.0, 0.0);
    contact_.depth_m = e_m;
    contact_.material = material_;
    input_.period_s = period_;
    input_.time_s = time_;
    input_.device = &state_;
    input_.previous_force_N = previous_force_N;
    input_.contacts = (e_m > 0.0 || contact_always) ? std::span<const Contact>(&contact_, 1)
                                                    : std::span<const Contact>();
    time_ += period_;
    started_ = true;
    return input_;
  }

  double period() const { return period_; }
  Material& material() { return material_; }

 private:
  Material material_;
  double period_;
  int object_;
  double time_ = 0.0;
  bool started_ = false;
  DeviceState state_;
  Contact contact_;
  TickInput input_;
};

// A stabilizer pressed through a ScriptedWall with its own force fed back as
// the force the device applied, summing the energy that force gave the
// handle (> 0: generated). The floor's normal is +y, so the handle moves by
// -de when e changes by de.
class FedBackWall {
 public:
  FedBackWall(Stabilizer& s, Material m) : stabilizer_(s), wall_(m) {}
  // The normal force commanded at penetration e (m), N.
  double tick(double e_m) {
    generated_J_ += applied_.y() * (e_prev_ - e_m);
    applied_ = stabilizer_.compute(wall_.tick(e_m, applied_));
    e_prev_ = e_m;
    return applied_.y();
  }
  double generated_J() const { return generated_J_; }

 private:
  Stabilizer& stabilizer_;
  ScriptedWall wall_;
  Eigen::Vector3d applied_ = Eigen::Vector3d::Zero();
  double e_prev_ = 0.0;
  double generated_J_ = 0.0;
};

// Normal force (y component) of a command.
inline double normal_force(const Eigen::Vector3d& f) { return f.y(); }

// Rounds to the encoder grid, like a quantized device reading.
inline double quantize(double x, double q) { return q > 0 ? q * std::round(x / q) : x; }

// Index of a signal by name, or -1.
inline int signal_index(const Stabilizer& s, const std::string& name) {
  const auto& names = s.signal_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}
inline double signal(const Stabilizer& s, const std::string& name) {
  std::vector<double> v(s.signal_names().size());
  s.read_signals(v);
  const int i = signal_index(s, name);
  return i < 0 ? std::nan("") : v[static_cast<std::size_t>(i)];
}

}  // namespace haptic::test
