#pragma once
// The scripted reference a hand operator tracks: a list of segments run one
// after the other (docs/operators.md). Each segment starts where the previous
// one ended. Time-based segments end after their duration; a press to a
// force ends when the hand feels that force on the handle, and force cycles
// (press to a force, ease off to a lower one, again) end after their count;
// both end early where the reference reaches their max_depth.
// After the last segment the reference holds still.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace haptic::plugins::simulated {

struct ScriptSegment {
  enum class Kind { move, press_depth, press_force, hold, cycles, force_cycles, tap, drag };
  Kind kind = Kind::hold;
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitY();  // unit
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();       // move: relative displacement
  Eigen::Vector3d target = Eigen::Vector3d::Zero();       // move: absolute end point
  bool absolute = false;                                  // move: use target
  double speed_m_per_s = 0.0;
  double depth_m = 0.0;         // press_depth, tap; press_force, force_cycles: the most it goes
  double duration_s = 0.0;      // hold, cycles, tap
  double amplitude_m = 0.0;     // cycles
  double frequency_Hz = 0.0;    // cycles
  double force_N = 0.0;         // press_force; force_cycles: the force that turns a press
  double low_force_N = 0.0;     // force_cycles: the force that turns an ease-off
  long long count = 0;          // force_cycles: press/ease-off cycles
  std::size_t path_begin = 0, path_end = 0;  // drag: points in HandScript's path list
  std::string summary;          // what it does, for people ("press to 1 N at 10 mm/s")
};

class HandScript {
 public:
  HandScript() = default;
  // Drag points are offsets from the drag segment's start point.
  HandScript(std::vector<ScriptSegment> segments, std::vector<Eigen::Vector3d> path_points);

  void reset(const Eigen::Vector3d& start_m) noexcept;
  // The reference at t_s (non-decreasing from call to call).
  void evaluate(double t_s, Eigen::Vector3d& x_m, Eigen::Vector3d& v_m_per_s) noexcept;
  // The force the hand feels it applies on the handle (N, world): ends a
  // press-to-force segment once its component along the press reaches the
  // target, and turns the reference of force cycles.
  void sense(double t_s, const Eigen::Vector3d& force_on_handle_N) noexcept;

  std::size_t segment() const noexcept { return index_; }
  bool finished() const noexcept { return index_ >= segments_.size(); }
  const std::vector<ScriptSegment>& segments() const noexcept { return segments_; }
  // How long each segment lasts from a reference that starts at `start_m`,
  // as far as is known before a run: NaN where contact decides (a press to a
  // force, force cycles) and for a move to a point after such a segment.
  std::vector<double> planned_durations(const Eigen::Vector3d& start_m) const;

 private:
  void begin_segment() noexcept;  // prepares segments_[index_] starting at start_, t0_
  void local(double tau_s, Eigen::Vector3d& x_m, Eigen::Vector3d& v_m_per_s) const noexcept;
  void advance_to(double t_s) noexcept;
  double force_cycles_travel(double tau_s) const noexcept;  // m from start_, along the press
  void turn_force_cycles(double tau_s, double pressing_N) noexcept;

  std::vector<ScriptSegment> segments_;
  std::vector<Eigen::Vector3d> path_;
  std::vector<double> path_length_;  // cumulative length at each point of path_, per drag
  std::size_t index_ = 0;
  double t0_ = 0.0;         // start time of the current segment
  double duration_ = 0.0;   // of the current segment
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d delta_ = Eigen::Vector3d::Zero();  // move/press: end - start
  // force_cycles: the reference moves along the press direction at +-speed
  // and turns where sense() says; travel_ is its distance from start_ (m) at
  // the last turn, turn_tau_ that turn's time in the segment (s).
  double travel_ = 0.0;
  double turn_tau_ = 0.0;
  int heading_ = 1;  // +1 pressing, -1 easing off
  long long cycles_done_ = 0;
  mutable std::size_t drag_piece_ = 0;               // cache for monotonic drag lookups
  // The last evaluate(): a hand asks for the same time up to three times a
  // sample (before and after sense(), and as the previous sample's end), and
  // the answer is the same while the segment state has not changed.
  bool cached_ = false;  // cleared by every change of the segment state
  double cached_t_s_ = 0.0;
  Eigen::Vector3d cached_x_ = Eigen::Vector3d::Zero(), cached_v_ = Eigen::Vector3d::Zero();
};

}  // namespace haptic::plugins::simulated
