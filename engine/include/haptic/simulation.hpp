#pragma once
// The capability of a device whose physics the engine advances (the
// simulated device, the replay device): Device::simulation() returns it.
// The driver (simulator.hpp) advances it after each tick with the force just
// written held (zero-order hold); the benchmark reads its exact energy
// bookkeeping and asks it about its simulated operator, instead of reading
// signal names or another plugin's JSON keys.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <boost/config.hpp>
#include <nlohmann/json.hpp>

#include "haptic/config.hpp"

namespace haptic {

// Cumulative energies since the start (or reset), J. The balance holds to
// rounding: kinetic - kinetic_initial = actuator + operator - damping -
// friction - end_stop.
struct EnergyBalance {
  double actuator_J = 0.0;  // work of the applied (saturated) actuator force on the handle
  double operator_J = 0.0;  // work of the operator on the handle (incl. its coupled damping)
  double damping_J = 0.0;   // dissipated by the device's own damping b_m
  double friction_J = 0.0;  // dissipated by Coulomb friction
  double end_stop_J = 0.0;  // taken by the workspace's end stops
  double kinetic_J = 0.0;   // now: handle (plus rigidly held hand) kinetic energy
  double dissipated_J() const { return damping_J + friction_J + end_stop_J; }
};

// One segment of a simulated operator's script, as the verdicts read it.
struct OperatorSegment {
  std::string type;            // "approach", "press", "hold", ... ("end": after the script)
  bool holds_contact = false;  // the operator means to stay in contact during it
  int continues = -1;          // the segment this one continues (a hold after its press), -1 none
  // The plan, for `haptic validate`'s timeline: what the segment does, in a
  // person's units ("press to 1 N at 10 mm/s, at most 50 mm"), and how long
  // it lasts when that is known before the run (NaN when contact decides,
  // as for a press to a force).
  std::string summary;
  double duration_s = std::nan("");
};

// A hand drawn from the operator population (docs/operators.md,
// "Populations"): what was drawn beside the hand's own parameters.
struct PopulationDraw {
  int sample = 0;
  bool firm_grasp = false;
  double landing_speed_m_per_s = 0.0;
  double press_force_N = 0.0;
  double cycle_amplitude_m = 0.0;
  double cycle_rate_Hz = 0.0;
};

// Which hand of the population to use: sample 0 is the scene's own.
struct PopulationRequest {
  std::uint64_t seed = 1;  // the population's seed (the scene's)
  int sample = 0;
};

struct OperatorDescription {
  std::string type;  // "hand", "push", "prescribed"; "" = no operator
  // The script's segments, then one {"end", holds_contact} for the time
  // after it (the reference holds still). Empty without a script.
  std::vector<OperatorSegment> segments;
  std::optional<PopulationDraw> population;  // set for samples > 0
  nlohmann::json section;                    // the operator section that runs (a drawn hand whole)
};

class BOOST_SYMBOL_VISIBLE Simulation {
 public:
  virtual ~Simulation();

  // Integrates the physics over dt_s with the last written force held.
  // Called on the servo thread: never allocates or throws.
  virtual void advance(double dt_s) noexcept = 0;
  // Back to the initial state, with a new random seed (the operator's noise).
  // Off the tick: may allocate.
  virtual void reset(std::uint64_t seed) = 0;

  // The exact energy bookkeeping, or false when the model keeps none.
  virtual bool energy(EnergyBalance& out) const noexcept;

  // Installs the operator a scene's "operator" section describes (null: none)
  // or, with request.sample > 0, that hand of the population drawn from
  // request.seed. Before the device is handed to an engine: its signal names
  // include the operator's. Throws SceneError naming `where`. A simulation
  // without operators ignores the section and refuses a sample.
  virtual void set_operator(const nlohmann::json& section, const std::string& where,
                            const PopulationRequest& request = {});
  virtual const OperatorDescription& operator_description() const;
  // The script segment the operator is in now (-1: no script); servo thread.
  virtual int operator_segment() const noexcept;
  // The key of a path inside the operator section the simulation runs
  // ("grip_damping", "script.2.depth", "force.1"), so that a --set of it is
  // checked like any key; empty when the path names none.
  virtual std::optional<ConfigKey> operator_key(std::string_view path) const;
  // Where the handle starts, world frame, m (zero unless the model says).
  virtual Eigen::Vector3d initial_position() const;
};

}  // namespace haptic
