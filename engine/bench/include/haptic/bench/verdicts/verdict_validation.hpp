#pragma once
// The labelled validation set of the stability classifier (docs/metrics.md,
// "Validation"): cases whose truth is known without the classifier, scored
// against its verdict, beside an independent energy criterion taken from the
// simulated device's own bookkeeping.
//  - Colgate: the plain spring on the simulated device under a constant 1 N
//    push, no friction, at 0.8 and 1.25 of the passivity bound 2 b / T (and
//    2 b / (3 T) with one sample of delay) for several (b, T, q), landing
//    from rest or at up to 0.5 m/s from several heights, short and long runs.
//    Truth: stable below, unstable above.
//  - synthetic traces: force chatter on a still handle, a decaying and a
//    sustained bounce, a slow drift, quantization dither, a growing
//    oscillation and a limit cycle.
//  - recorded runs: the decaying bounce of scenes/flat_wall.json at 0.7 N/mm
//    without friction (stable) and TDPA's buzz on
//    scenes/paper/flat_surface.json at 5 N/mm (force chatter).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/metrics/contact_trace.hpp"
#include "haptic/bench/verdicts/stability.hpp"
#include "haptic/registry.hpp"

namespace haptic::bench {

// The independent criterion, from the device's own bookkeeping on the true
// state:
//  - when the handle still bounces in the last half of the contact phase
//    (two or more contacts from free space back to free space), the contact
//    is active when the handle leaves with at least the kinetic energy it
//    landed with (median over those contacts; at the boundary the wall
//    stores nothing and the push's work cancels);
//  - otherwise the motion goes on (a limit cycle, or growing) when the last
//    third of the phase dissipates (damping and friction) at least 0.9 of
//    what the middle third did, more than a tolerated oscillation would:
//    1/2 b (w_n A)^2 per second with w_n = sqrt(K / m) and A half the
//    classifier's peak-to-peak limit. Under a conservative push only the
//    wall can supply what is dissipated.
// Needs trace.dissipated_energy_J (and kinetic_energy_J for bounces).
struct EnergyVerdict {
  bool unstable = false;
  std::size_t bounces = 0;          // contacts judged by their energy gain (0: the dissipation trend was used)
  double contact_energy_gain = 0;   // median kinetic energy out / in
  double middle_dissipated_J = 0, dissipated_J = 0;  // middle and last third
  double tolerated_power_W = 0;
};
EnergyVerdict energy_criterion(const ContactTrace& trace, double begin_s, double end_s, double stiffness_N_per_m,
                               double mass_kg, double damping_N_s_per_m, double limit_m);

struct ValidationCase {
  std::string group;  // colgate, colgate_delay, synthetic, recorded
  std::string name;
  bool truth_stable = true;
  std::optional<Instability> truth_kind;  // when the truth names the kind (synthetic, recorded)
  Instability verdict = Instability::none;
  std::string reason;
  std::optional<bool> energy_unstable;  // where the device's bookkeeping applies
  bool correct() const;                 // stability right (and the kind, when named)
};

struct ValidationOptions {
  std::filesystem::path scenes_dir;  // the project's scenes/ (for the recorded cases)
  int jobs = 1;
};

std::vector<ValidationCase> validate_classifier(PluginRegistry& registry, const ValidationOptions& options);

// The confusion table (truth x verdict kind) and the energy criterion's
// agreement, as text for people.
std::string confusion_table(const std::vector<ValidationCase>& cases);

nlohmann::json to_json(const std::vector<ValidationCase>& cases);

}  // namespace haptic::bench
