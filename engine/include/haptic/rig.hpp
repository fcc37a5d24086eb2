#pragma once
// Several devices in one servo loop: one Engine per device (its own
// collision proxy, stabilizer instance and safety layer), ticked in the
// scene's order at one period. A fault on any device stops them all with
// zero force: in a bimanual or teleoperation set-up the other hand must not
// keep pushing on its own. A scene with one device is a rig of one, with
// the engine's own record columns.
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <boost/config.hpp>

#include "haptic/engine.hpp"

namespace haptic {

class BOOST_SYMBOL_VISIBLE Rig {
 public:
  // build_rig() (scene_builder.hpp) makes one from a scene.
  Rig(std::vector<std::string> names, std::vector<std::unique_ptr<Engine>> engines);
  // A rig of one engine it does not own (how run(Engine&) drives an engine).
  static Rig of(Engine& engine);

  std::size_t size() const { return engines_.size(); }
  Engine& engine(std::size_t i) { return *engines_[i]; }
  const Engine& engine(std::size_t i) const { return *engines_[i]; }
  const std::string& name(std::size_t i) const { return names_[i]; }

  // Starts every device, or none: a device that fails to start stops the
  // ones already started, and the error names it.
  void start();
  void stop() noexcept;
  bool running() const;
  // One tick of every engine, in order. False once any has stopped; the
  // others are then stopped too, with zero force.
  bool tick(double period_s) noexcept;
  void emergency_stop(const char* reason) noexcept;
  // Advances the physics of the simulated devices still running by dt_s
  // (the force just written held); hardware is left alone.
  void advance(double dt_s) noexcept;
  // "" while running; else the first fault, prefixed with its device's name
  // when there are several.
  std::string fault() const;

  // One device: the engine's columns. Several: time_s, then each engine's
  // other columns prefixed "NAME.".
  std::vector<std::string> record_columns() const;
  void record_row(std::span<double> row) const noexcept;

 private:
  Rig() = default;
  std::vector<std::string> names_;
  std::vector<Engine*> engines_;
  std::vector<std::unique_ptr<Engine>> owned_;
  std::vector<std::size_t> widths_;      // each engine's record column count (fixed at construction)
  mutable std::vector<double> scratch_;  // one engine's row, for record_row()
  std::size_t first_fault_ = static_cast<std::size_t>(-1);
};

}  // namespace haptic
