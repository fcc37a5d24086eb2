#include "hand_script.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace haptic::plugins::simulated {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

HandScript::HandScript(std::vector<ScriptSegment> segments, std::vector<Eigen::Vector3d> path_points)
    : segments_(std::move(segments)), path_(std::move(path_points)), path_length_(path_.size(), 0.0) {
  // Cumulative arc length along each drag path, starting at its start point.
  for (const auto& s : segments_) {
    if (s.kind != ScriptSegment::Kind::drag) continue;
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    double length = 0.0;
    for (std::size_t i = s.path_begin; i < s.path_end; ++i) {
      length += (path_[i] - previous).norm();
      path_length_[i] = length;
      previous = path_[i];
    }
  }
}

void HandScript::reset(const Eigen::Vector3d& start_m) noexcept {
  index_ = 0;
  t0_ = 0.0;
  start_ = start_m;
  begin_segment();
}

void HandScript::begin_segment() noexcept {
  cached_ = false;
  drag_piece_ = 0;
  delta_.setZero();
  duration_ = 0.0;
  travel_ = 0.0;
  turn_tau_ = 0.0;
  heading_ = 1;
  cycles_done_ = 0;
  if (finished()) return;
  const ScriptSegment& s = segments_[index_];
  using K = ScriptSegment::Kind;
  switch (s.kind) {
    case K::move:
      delta_ = s.absolute ? Eigen::Vector3d(s.target - start_) : s.offset;
      duration_ = s.speed_m_per_s > 0.0 ? delta_.norm() / s.speed_m_per_s : 0.0;
      break;
    case K::press_depth:
      delta_ = s.direction * s.depth_m;
      duration_ = s.speed_m_per_s > 0.0 ? s.depth_m / s.speed_m_per_s : 0.0;
      break;
    case K::press_force:
      // Runs until sense() ends it, at most until depth_m.
      duration_ = s.speed_m_per_s > 0.0 ? s.depth_m / s.speed_m_per_s : 0.0;
      break;
    case K::force_cycles:
      // Runs until sense() has counted its cycles; a zero count ends at once.
      duration_ = s.count > 0 ? std::numeric_limits<double>::infinity() : 0.0;
      break;
    case K::hold:
    case K::cycles:
    case K::tap:
      duration_ = s.duration_s;
      break;
    case K::drag: {
      const double length = s.path_end > s.path_begin ? path_length_[s.path_end - 1] : 0.0;
      duration_ = s.speed_m_per_s > 0.0 ? length / s.speed_m_per_s : 0.0;
      break;
    }
  }
}

std::vector<double> HandScript::planned_durations(const Eigen::Vector3d& start_m) const {
  // begin_segment()'s durations, from a copy that walks the script without a wall.
  HandScript walk(*this);
  walk.reset(start_m);
  std::vector<double> out;
  bool start_known = true;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& s : segments_) {
    using K = ScriptSegment::Kind;
    const bool contact_decides = s.kind == K::press_force || s.kind == K::force_cycles;
    const bool needs_start = s.kind == K::move && s.absolute;
    out.push_back(contact_decides || (needs_start && !start_known) ? nan : walk.duration_);
    if (contact_decides) start_known = false;
    // The next segment starts where this one ends (a press to a force: at most max_depth along it).
    Eigen::Vector3d end, v;
    walk.local(std::isfinite(walk.duration_) ? walk.duration_ : 0.0, end, v);
    walk.start_ = end;
    ++walk.index_;
    walk.begin_segment();
  }
  return out;
}

void HandScript::local(double tau, Eigen::Vector3d& x, Eigen::Vector3d& v) const noexcept {
  x = start_;
  v.setZero();
  if (finished()) return;
  const ScriptSegment& s = segments_[index_];
  using K = ScriptSegment::Kind;
  switch (s.kind) {
    case K::move:
    case K::press_depth:
      if (duration_ > 0.0) {
        x += delta_ * (tau / duration_);
        v = delta_ / duration_;
      }
      break;
    case K::press_force:
      x += s.direction * (s.speed_m_per_s * tau);
      v = s.direction * s.speed_m_per_s;
      break;
    case K::force_cycles: {
      const double d = force_cycles_travel(tau);
      x += s.direction * d;
      if (std::abs(d) < s.depth_m) v = s.direction * (heading_ * s.speed_m_per_s);
      break;
    }
    case K::hold:
      break;
    case K::cycles: {
      // Presses A*(1 - cos(w t)) deeper than the hold point and back: peak
      // to peak 2A, starting and ending at rest.
      const double w = kTwoPi * s.frequency_Hz;
      x += s.direction * (s.amplitude_m * (1.0 - std::cos(w * tau)));
      v = s.direction * (s.amplitude_m * w * std::sin(w * tau));
      break;
    }
    case K::tap: {
      if (duration_ > 0.0) {
        const double w = kTwoPi / duration_;
        x += s.direction * (0.5 * s.depth_m * (1.0 - std::cos(w * tau)));
        v = s.direction * (0.5 * s.depth_m * w * std::sin(w * tau));
      }
      break;
    }
    case K::drag: {
      if (s.path_end <= s.path_begin || duration_ <= 0.0) break;
      const double along = s.speed_m_per_s * tau;
      std::size_t i = s.path_begin + drag_piece_;
      if (i >= s.path_end || (i > s.path_begin && path_length_[i - 1] > along)) {
        i = s.path_begin;  // not monotonic: search from the start
      }
      while (i + 1 < s.path_end && path_length_[i] < along) ++i;
      drag_piece_ = i - s.path_begin;
      const Eigen::Vector3d a = i > s.path_begin ? path_[i - 1] : Eigen::Vector3d::Zero();
      const double la = i > s.path_begin ? path_length_[i - 1] : 0.0;
      const Eigen::Vector3d b = path_[i];
      const double piece = path_length_[i] - la;
      if (piece > 0.0) {
        const Eigen::Vector3d dir = (b - a) / piece;
        x += a + dir * std::min(along - la, piece);
        v = dir * s.speed_m_per_s;
      } else {
        x += b;
      }
      break;
    }
  }
}

void HandScript::advance_to(double t_s) noexcept {
  while (!finished() && t_s >= t0_ + duration_) {
    Eigen::Vector3d end, v;
    local(duration_, end, v);
    start_ = end;
    t0_ += duration_;
    ++index_;
    begin_segment();
  }
}

void HandScript::evaluate(double t_s, Eigen::Vector3d& x_m, Eigen::Vector3d& v_m_per_s) noexcept {
  // Again at the same time and state: advance_to() would do nothing and
  // local() give the same values.
  if (cached_ && t_s == cached_t_s_) {
    x_m = cached_x_;
    v_m_per_s = cached_v_;
    return;
  }
  advance_to(t_s);
  local(t_s - t0_, x_m, v_m_per_s);
  cached_ = true;
  cached_t_s_ = t_s;
  cached_x_ = x_m;
  cached_v_ = v_m_per_s;
}

void HandScript::sense(double t_s, const Eigen::Vector3d& force_on_handle_N) noexcept {
  advance_to(t_s);
  if (finished()) return;
  const ScriptSegment& s = segments_[index_];
  const double pressing_N = force_on_handle_N.dot(s.direction);
  if (s.kind == ScriptSegment::Kind::force_cycles) {
    turn_force_cycles(t_s - t0_, pressing_N);
    return;
  }
  if (s.kind != ScriptSegment::Kind::press_force) return;
  if (pressing_N < s.force_N) return;
  Eigen::Vector3d here, v;
  local(t_s - t0_, here, v);
  start_ = here;
  t0_ = t_s;
  ++index_;
  begin_segment();
}

double HandScript::force_cycles_travel(double tau_s) const noexcept {
  // Never farther than depth_m in or back from the segment's start.
  const ScriptSegment& s = segments_[index_];
  return std::clamp(travel_ + heading_ * s.speed_m_per_s * (tau_s - turn_tau_), -s.depth_m, s.depth_m);
}

void HandScript::turn_force_cycles(double tau_s, double pressing_N) noexcept {
  const ScriptSegment& s = segments_[index_];
  const double travel = force_cycles_travel(tau_s);
  // The reference stopped at max_depth without the hand feeling the force
  // (no wall within reach, or it gave way): the segment ends there, as a
  // press to a force does.
  const bool stuck = std::abs(travel) >= s.depth_m;
  const bool turn = heading_ > 0 ? pressing_N >= s.force_N : pressing_N <= s.low_force_N;
  if (!turn && !stuck) return;
  travel_ = travel;
  turn_tau_ = tau_s;
  cached_ = false;
  if (stuck || (heading_ < 0 && ++cycles_done_ >= s.count)) {
    start_ += s.direction * travel_;
    t0_ += tau_s;
    ++index_;
    begin_segment();
    return;
  }
  heading_ = -heading_;
}

}  // namespace haptic::plugins::simulated
