#pragma once
// A device that plays a recorded motion, open loop: read() returns the
// log's position (and velocity) at the device's time, write() records the
// force and moves nothing. The clock is the sum of advance(dt) calls (the
// fast loop and the real-time loop both call it after each tick), so the
// replay runs at the scene's device rate in either mode. It is its own
// Simulation (no hardware: --fast may drive it; no energy bookkeeping, no
// operator) and its own RecordedInput (the log comes to an end).
//
// At the end of the log read() returns false and last_error() says
// "replay: <file> ended at t = ... s": the engine then stops with zero force.
// A run of exactly as many ticks as the log has samples never reads past it.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "haptic/device.hpp"
#include "haptic/recorded_input.hpp"
#include "haptic/simulation.hpp"
#include "log_cursor.hpp"
#include "replay_log.hpp"

namespace haptic::plugins::replay {

class ReplayDevice final : public Device, public Simulation, public RecordedInput {
 public:
  ReplayDevice(DeviceInfo info, ReplayLog log);
  ReplayDevice(const ReplayDevice&) = delete;  // the cursor points into log_
  ReplayDevice& operator=(const ReplayDevice&) = delete;

  const DeviceInfo& info() const override { return info_; }
  void open() override {}
  void enable_forces() override { forces_ = true; }
  void disable_forces() noexcept override { forces_ = false; }
  void close() noexcept override { forces_ = false; }
  bool read(DeviceState& out) noexcept override;
  bool write(const Eigen::Vector3d& force_N) noexcept override;
  std::string last_error() const override { return error_ ? *error_ : std::string(); }
  Simulation* simulation() noexcept override { return this; }
  const RecordedInput* recorded_input() const noexcept override { return this; }

  void advance(double dt_s) noexcept override;
  void reset(std::uint64_t seed) override;
  bool input_ended() const noexcept override { return error_ == &ended_message_; }

  const std::vector<std::string>& signal_names() const override { return names_; }
  void read_signals(std::span<double> out) const noexcept override;

  // For tests and tools.
  const ReplayLog& log() const noexcept { return log_; }
  const LogCursor& cursor() const noexcept { return cursor_; }
  double time() const noexcept { return t_; }
  const Eigen::Vector3d& written_force() const noexcept { return force_; }

 private:
  DeviceInfo info_;
  ReplayLog log_;
  LogCursor cursor_;
  double t_ = 0.0;  // replay time, s (0 = the log's first sample)
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();  // last force written, N (zero while forces are off)
  bool forces_ = false;
  // Messages built before the run: read() and write() never allocate.
  std::string ended_message_;
  std::string non_finite_message_;
  const std::string* error_ = nullptr;
  std::vector<std::string> names_;
};

}  // namespace haptic::plugins::replay
