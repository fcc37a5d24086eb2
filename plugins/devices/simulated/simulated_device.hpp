#pragma once
// A simulated impedance-type haptic device. Per actuated axis
//   (m + m_op) x'' + (b_m + b_op) x' + f_c sgn(x') = F_op + sat(u(t - delay))
// with the commanded force held over each sample (zero-order hold), solved
// exactly in `substeps` pieces per sample (the operator's force is held over
// each piece), Coulomb stick/slip friction, encoder quantization of the
// measured position, a backward-difference velocity estimate, peak
// saturation, a thermal continuous-force limit and, when the profile gives
// a workspace, hard end stops at its faces. Axes beyond `dof` are
// locked. Deterministic: no state outside the object, randomness only in the
// operator, from the seed.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "axis_dynamics.hpp"
#include "force_delay_line.hpp"
#include "hand_operator.hpp"
#include "haptic/device.hpp"
#include "haptic/simulation.hpp"
#include "operator_model.hpp"
#include "position_sensor.hpp"
#include "thermal_limiter.hpp"

namespace haptic::plugins::simulated {

struct SimulatedDeviceParams {
  DeviceInfo info;  // mass, damping and friction must be numbers
  Eigen::Vector3d initial_position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_velocity_m_per_s = Eigen::Vector3d::Zero();
  int substeps = 8;                        // exact pieces per sample
  double thermal_time_constant_s = 10.0;   // continuous-force model
  double velocity_cutoff_Hz = 0.0;         // velocity estimate low-pass (0 = raw difference)
  // Fault injection (tests of the safety layer), device time in s; inf = never.
  double fault_nan_position_at_s = std::numeric_limits<double>::infinity();  // read() reports NaN
  double fault_freeze_at_s = std::numeric_limits<double>::infinity();        // time stamp stops (stuck)
  double fault_slow_write_at_s = std::numeric_limits<double>::infinity();    // write() takes long ...
  double fault_slow_write_for_s = 0.0;                                       // ... for this long
  double fault_slow_write_us = 0.0;                                          // ... this much per call
};

// The device is its own Simulation (haptic/simulation.hpp): the engine
// advances it, the benchmark reads its energy bookkeeping (EnergyBalance)
// and gives it its operator (set_operator, from the scene's "operator"
// section or a hand of the population).
class SimulatedDevice final : public Device, public Simulation {
 public:
  SimulatedDevice(const SimulatedDeviceParams& params, std::unique_ptr<OperatorModel> op,
                  std::uint64_t seed);
  // The operator for tests that build one by hand (set_operator parses a section).
  void install_operator(std::unique_ptr<OperatorModel> op);

  const DeviceInfo& info() const override { return params_.info; }
  void open() override { open_ = true; }
  void enable_forces() override { forces_ = true; }
  void disable_forces() noexcept override { forces_ = false; }
  void close() noexcept override {
    forces_ = false;
    open_ = false;
  }
  bool read(DeviceState& out) noexcept override;
  bool write(const Eigen::Vector3d& force_N) noexcept override;
  std::string last_error() const override { return error_; }
  Simulation* simulation() noexcept override { return this; }

  // Simulation
  void advance(double dt_s) noexcept override;
  void reset(std::uint64_t seed) override;
  bool energy(EnergyBalance& out) const noexcept override;
  void set_operator(const nlohmann::json& section, const std::string& where,
                    const PopulationRequest& request = {}) override;
  const OperatorDescription& operator_description() const override { return description_; }
  int operator_segment() const noexcept override { return op_ ? op_->segment() : -1; }
  std::optional<ConfigKey> operator_key(std::string_view path) const override;
  Eigen::Vector3d initial_position() const override { return params_.initial_position_m; }

  const std::vector<std::string>& signal_names() const override { return names_; }
  void read_signals(std::span<double> out) const noexcept override;

  // For tests and tools.
  const Eigen::Vector3d& true_position() const noexcept { return x_; }
  const Eigen::Vector3d& true_velocity() const noexcept { return v_; }
  const Eigen::Vector3d& applied_force() const noexcept { return applied_; }
  // Mean operator force over the last sample (impulse / dt), N.
  const Eigen::Vector3d& operator_force() const noexcept { return operator_force_; }
  const EnergyBalance& energy() const noexcept { return energy_; }
  double time() const noexcept { return t_; }
  const SimulatedDeviceParams& params() const noexcept { return params_; }
  const ThermalLimiter& thermal() const noexcept { return thermal_; }
  OperatorModel* operator_model() noexcept { return op_.get(); }

 private:
  // The substeps under the operator `op` (may be null): instantiated for the
  // hand (HandOperator, final), so that its per-substep calls are direct and
  // inline, and for any other operator through the interface.
  // Dof > 0: the actuated axes known at compile time (for a hand on 3 or 2
  // axes), so that the axis loop unrolls; else dof_.
  template <class Op, int Dof = 0>
  void advance_dynamic(Op* op, double dt_s) noexcept;
  void advance_prescribed(double dt_s) noexcept;
  // The workspace's end stop on `axis` after a substep that ended at s,
  // with `force_N` (actuator + operator) acting on it.
  void end_stop(int axis, AxisState& s, double force_N, EnergyBalance& energy) noexcept;
  double kinetic() const noexcept;

  SimulatedDeviceParams params_;
  std::unique_ptr<OperatorModel> op_;
  HandOperator* hand_ = nullptr;  // op_ when it is a hand (the common case), else null
  OperatorCoupling coupling_;
  std::array<AxisDynamics, 3> axes_;
  int dof_ = 3;
  ForceDelayLine delay_;
  ThermalLimiter thermal_;
  PositionSensor sensor_;

  Eigen::Vector3d x_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d applied_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d operator_force_ = Eigen::Vector3d::Zero();
  EnergyBalance energy_;
  OperatorDescription description_;
  std::uint64_t seed_ = 1;
  double t_ = 0.0;
  long long end_stop_hits_ = 0;  // substeps that ended on an end stop
  bool open_ = false, forces_ = false;
  const char* error_ = "";
  std::vector<std::string> names_;
  std::size_t own_signals_ = 0;
};

}  // namespace haptic::plugins::simulated
