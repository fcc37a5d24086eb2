#include "simulated_device.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "haptic/errors.hpp"
#include "operator_factory.hpp"
#include "operator_population.hpp"
#include "prescribed_motion.hpp"

namespace haptic::plugins::simulated {

SimulatedDevice::SimulatedDevice(const SimulatedDeviceParams& params, std::unique_ptr<OperatorModel> op,
                                 std::uint64_t seed)
    : params_(params),
      dof_(params.info.dof),
      delay_(params.info.delay_samples),
      thermal_(params.info.max_force_N, params.info.continuous_force_N, params.thermal_time_constant_s),
      sensor_(params.info.encoder_resolution_m, params.velocity_cutoff_Hz),
      seed_(seed) {
  const DeviceInfo& i = params_.info;
  if (!(i.mass_kg > 0.0) || !(i.damping_N_s_per_m >= 0.0) || !(i.friction_N >= 0.0))
    throw DeviceError(i.model + ": the simulated device needs a mass > 0 and damping, friction >= 0");
  if (params_.substeps < 1) throw DeviceError(i.model + ": substeps must be at least 1");
  install_operator(std::move(op));
}

void SimulatedDevice::install_operator(std::unique_ptr<OperatorModel> op) {
  op_ = std::move(op);
  hand_ = dynamic_cast<HandOperator*>(op_.get());
  coupling_ = op_ ? op_->coupling() : OperatorCoupling{};
  const DeviceInfo& i = params_.info;
  for (auto& a : axes_)
    a = AxisDynamics(i.mass_kg + coupling_.mass_kg, i.damping_N_s_per_m + coupling_.damping_N_s_per_m,
                     i.friction_N);
  names_ = {"true_x_m",           "true_y_m",           "true_z_m",
            "true_vx_m_per_s",    "true_vy_m_per_s",    "true_vz_m_per_s",
            "applied_force_x_N",  "applied_force_y_N",  "applied_force_z_N",
            "operator_force_x_N", "operator_force_y_N", "operator_force_z_N",
            "energy_actuator_J",  "energy_damping_J",   "energy_friction_J",
            "energy_kinetic_J",   "energy_operator_J",  "thermal_mean_square_N2",
            "thermal_limited",    "energy_end_stop_J",  "end_stop_hits"};
  own_signals_ = names_.size();
  if (op_)
    for (const auto& n : op_->signal_names()) names_.push_back(n);
  reset(seed_);
}

void SimulatedDevice::set_operator(const nlohmann::json& section, const std::string& where,
                                   const PopulationRequest& request) {
  OperatorDescription d;
  d.section = section;
  if (request.sample > 0) {
    PopulationDraw draw;
    d.section = sample_operator(section, where, params_.info.continuous_force_N, request, draw);
    d.population = draw;
  }
  auto op = make_operator(&d.section, where, params_.initial_position_m, seed_);
  if (d.section.is_object()) {
    d.type = d.section.value("type", "");
    d.segments = describe_script(d.section, op.get());
  }
  install_operator(std::move(op));
  description_ = std::move(d);
}

std::optional<ConfigKey> SimulatedDevice::operator_key(std::string_view path) const {
  return simulated::operator_key(description_.section, path);
}

bool SimulatedDevice::energy(EnergyBalance& out) const noexcept {
  out = energy_;
  return true;
}

double SimulatedDevice::kinetic() const noexcept {
  const double m = params_.info.mass_kg + coupling_.mass_kg;
  return 0.5 * m * v_.squaredNorm();
}

void SimulatedDevice::reset(std::uint64_t seed) {
  seed_ = seed;
  x_ = params_.initial_position_m;
  v_ = params_.initial_velocity_m_per_s;
  for (int a = dof_; a < 3; ++a) v_[a] = 0.0;  // locked axes
  if (op_) {
    op_->reset(seed);
    if (op_->prescribes_motion()) op_->motion(0.0, x_, v_);
  }
  t_ = 0.0;
  applied_.setZero();
  operator_force_.setZero();
  energy_ = EnergyBalance{};
  energy_.kinetic_J = kinetic();
  end_stop_hits_ = 0;
  delay_.reset();
  thermal_.reset();
  sensor_.reset(x_, v_);
  error_ = "";
}

bool SimulatedDevice::read(DeviceState& out) noexcept {
  out.position_m = sensor_.position();
  out.velocity_m_per_s = sensor_.velocity();
  out.buttons = 0;
  out.time_s = std::min(t_, params_.fault_freeze_at_s);
  if (t_ >= params_.fault_nan_position_at_s) out.position_m.y() = std::numeric_limits<double>::quiet_NaN();
  return true;
}

bool SimulatedDevice::write(const Eigen::Vector3d& force_N) noexcept {
  if (!force_N.allFinite()) {
    error_ = "simulated device: a non-finite force was written (ignored, zero applied)";
    delay_.push(Eigen::Vector3d::Zero());
    return false;
  }
  delay_.push(forces_ ? force_N : Eigen::Vector3d::Zero());
  if (t_ >= params_.fault_slow_write_at_s && t_ < params_.fault_slow_write_at_s + params_.fault_slow_write_for_s)
    std::this_thread::sleep_for(std::chrono::duration<double, std::micro>(params_.fault_slow_write_us));
  return true;
}

void SimulatedDevice::advance(double dt_s) noexcept {
  if (!(dt_s > 0.0)) return;
  // The force due now (after the delay), on the actuated axes, within the
  // peak or (when hot) the continuous limit, held over the whole sample.
  Eigen::Vector3d u = forces_ ? delay_.output() : Eigen::Vector3d::Zero();
  for (int a = dof_; a < 3; ++a) u[a] = 0.0;
  const double limit = thermal_.limit();
  const double n = u.norm();
  if (n > limit) u *= limit / n;
  applied_ = u;

  if (hand_ && dof_ == 3)
    advance_dynamic<HandOperator, 3>(hand_, dt_s);
  else if (hand_ && dof_ == 2)
    advance_dynamic<HandOperator, 2>(hand_, dt_s);
  else if (hand_)
    advance_dynamic(hand_, dt_s);
  else if (op_ && op_->prescribes_motion())
    advance_prescribed(dt_s);
  else
    advance_dynamic(op_.get(), dt_s);

  thermal_.update(applied_.norm(), dt_s);
  t_ += dt_s;
  energy_.kinetic_J = kinetic();
  sensor_.sample(x_, dt_s);
}

template <class Op, int Dof>
void SimulatedDevice::advance_dynamic(Op* op, double dt_s) noexcept {
  const int dof = Dof > 0 ? Dof : dof_;
  const int n = params_.substeps;
  const double h = dt_s / n;
  if (axes_[0].step_s() != h)
    for (auto& a : axes_) a.set_step(h);
  const double b_dev = params_.info.damping_N_s_per_m;
  const double b_op = coupling_.damping_N_s_per_m;

  // The state in locals over the substeps (stored back once): the same
  // operations in the same order as on the members.
  Eigen::Vector3d x = x_, v = v_;
  const Eigen::Vector3d applied = applied_;
  EnergyBalance energy = energy_;
  if (op) op->begin_sample(t_, dt_s, x, v);
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
  double t = t_;
  for (int k = 0; k < n; ++k) {
    Eigen::Vector3d held = Eigen::Vector3d::Zero();
    if (op) {
      op->step(t, h, x, v);
      held = op->held_force(t, h, x, v);
    }
    for (int a = 0; a < dof; ++a) {
      AxisState s{x[a], v[a]};
      const AxisStep w = axes_[a].advance(s, applied[a] + held[a], h);
      const double dx = s.x_m - x[a];
      energy.actuator_J += applied[a] * dx;
      energy.operator_J += held[a] * dx - b_op * w.v_squared_integral;
      energy.damping_J += b_dev * w.v_squared_integral;
      energy.friction_J += w.friction_J;
      impulse[a] += held[a] * h - b_op * dx;  // integral of v dt is dx
      end_stop(a, s, applied[a] + held[a], energy);
      x[a] = s.x_m;
      v[a] = s.v_m_per_s;
    }
    t += h;
  }
  x_ = x;
  v_ = v;
  energy_ = energy;
  operator_force_ = impulse / dt_s;
}

void SimulatedDevice::end_stop(int axis, AxisState& s, double force_N, EnergyBalance& energy) noexcept {
  // A hard, perfectly inelastic end stop at the workspace's face: the handle
  // is put back on it and its outward speed taken. The stop's impulse takes
  // the kinetic energy and the work the forces did past the face, which
  // keeps the energy balance exact.
  const double lo = params_.info.workspace_min_m[axis], hi = params_.info.workspace_max_m[axis];
  const double face = s.x_m > hi ? hi : (s.x_m < lo ? lo : s.x_m);
  if (face == s.x_m) return;
  const double past = s.x_m - face;
  const double outward_v = (past > 0.0) == (s.v_m_per_s > 0.0) ? s.v_m_per_s : 0.0;
  const double m = axes_[static_cast<std::size_t>(axis)].mass();
  energy.actuator_J -= applied_[axis] * past;
  energy.operator_J -= (force_N - applied_[axis]) * past;
  energy.end_stop_J += 0.5 * m * outward_v * outward_v - force_N * past;
  s.x_m = face;
  s.v_m_per_s -= outward_v;
  ++end_stop_hits_;
}

void SimulatedDevice::advance_prescribed(double dt_s) noexcept {
  // The motion is imposed; damping and friction take what they take, the
  // operator supplies the balance. Friction work per substep is f_c|dx|
  // (exact unless a turning point falls inside a substep).
  const auto& motion = static_cast<const PrescribedMotion&>(*op_);
  const int n = params_.substeps;
  const double h = dt_s / n;
  const double m = params_.info.mass_kg;
  const double b = params_.info.damping_N_s_per_m;
  const double fc = params_.info.friction_N;
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
  double t = t_;
  for (int k = 0; k < n; ++k) {
    Eigen::Vector3d x1, v1;
    motion.motion(t + h, x1, v1);
    const Eigen::Vector3d i2 = motion.v_squared_integral(t, t + h);
    for (int a = 0; a < 3; ++a) {
      if (a >= dof_) {
        x1[a] = x_[a];
        v1[a] = 0.0;
        continue;
      }
      const double dx = x1[a] - x_[a];
      const double dke = 0.5 * m * (v1[a] * v1[a] - v_[a] * v_[a]);
      const double work_act = applied_[a] * dx;
      const double damp = b * i2[a];
      const double fric = fc * std::abs(dx);
      energy_.actuator_J += work_act;
      energy_.damping_J += damp;
      energy_.friction_J += fric;
      energy_.operator_J += dke - work_act + damp + fric;
      const double sgn = dx > 0.0 ? 1.0 : (dx < 0.0 ? -1.0 : 0.0);
      impulse[a] += m * (v1[a] - v_[a]) - applied_[a] * h + b * dx + fc * sgn * h;
    }
    x_ = x1;
    v_ = v1;
    t += h;
  }
  operator_force_ = impulse / dt_s;
}

void SimulatedDevice::read_signals(std::span<double> out) const noexcept {
  if (out.size() < names_.size()) return;
  for (int i = 0; i < 3; ++i) {
    out[i] = x_[i];
    out[3 + i] = v_[i];
    out[6 + i] = applied_[i];
    out[9 + i] = operator_force_[i];
  }
  out[12] = energy_.actuator_J;
  out[13] = energy_.damping_J;
  out[14] = energy_.friction_J;
  out[15] = energy_.kinetic_J;
  out[16] = energy_.operator_J;
  out[17] = thermal_.mean_square_N2();
  out[18] = thermal_.limited() ? 1.0 : 0.0;
  out[19] = energy_.end_stop_J;
  out[20] = static_cast<double>(end_stop_hits_);
  if (op_) op_->read_signals(out.subspan(own_signals_));
}

}  // namespace haptic::plugins::simulated
