#include "haptic/bench/report/record_units.hpp"

namespace haptic::bench {

const nlohmann::json& run_record_units() {
  static const nlohmann::json units = {
      {"run_index", "1"},
      {"desired_stiffness", "N/m"},
      {"seed", "1"},
      {"operator_sample", "1"},
      {"operator.sample", "1"},
      {"operator.landing_speed", "m/s"},
      {"operator.press_force", "N"},
      {"operator.cycle_amplitude", "m"},
      {"operator.cycle_rate", "Hz"},
      {"duration", "s"},
      {"felt_vibration", "N"},
      {"settling_time", "s"},
      {"contact_losses", "1"},
      {"contact_phases", "1"},
      {"displayed_stiffness", "N/m"},
      {"displayed_stiffness_slope", "N/m"},
      {"displayed_stiffness_x", "N/m"},
      {"displayed_stiffness_y", "N/m"},
      {"displayed_stiffness_z", "N/m"},
      {"rate_hardness", "N/m"},
      {"peak_force", "N"},
      {"peak_force_fraction", "1"},
      {"saturated_ticks", "1"},
      {"energy_generated", "J"},
      {"energy_generated_max_cycle", "J"},
      {"energy_generated_max_contact", "J"},
      {"energy_per_contact", "J"},
      {"energy_per_cycle_trend", "J"},
      {"oscillation_peak_to_peak", "m"},
      {"oscillation_peak_to_peak_counts", "1"},
      {"oscillation_growth", "1"},
      {"boundary_shift", "m"},
      {"exit_force_jump", "N"},
      {"exit_force_jump_max", "N"},
      {"cycles_to_converge", "1"},
      {"pressing_paths", "1"},
      {"contacts", "1"},
      {"objects.desired_stiffness", "N/m"},
      {"objects.displayed_stiffness", "N/m"},
      {"objects.displayed_stiffness_slope", "N/m"},
      {"objects.rate_hardness", "N/m"},
      {"objects.boundary_shift", "m"},
      {"objects.exit_force_jump", "N"},
      {"objects.cycles_to_converge", "1"},
      {"objects.pressing_paths", "1"},
      {"objects.contacts", "1"},
  };
  return units;
}

}  // namespace haptic::bench
