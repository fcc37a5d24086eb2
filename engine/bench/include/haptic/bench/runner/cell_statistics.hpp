#pragma once
// Per-cell statistics of a benchmark report: one cell per scene x
// stabilizer x stiffness, over its operator samples and seeds (docs/metrics.md,
// "Cells").
#include <cstddef>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/statistics.hpp"

namespace haptic::bench {

// {"median", "iqr": [q1, q3]} of the finite values (nulls when none);
// quartiles by linear interpolation between order statistics.
nlohmann::json median_iqr(std::vector<double> values);

// The cells of a report's runs, in run order of first appearance:
// scene, stabilizer, desired_stiffness (null: the scene's own), operators
// (runs with a verdict), stable_fraction, stable_fraction_ci95, failing
// (operator samples and seeds of the unstable runs), instabilities (count
// per kind), and median/IQR of displayed_stiffness, rate_hardness,
// felt_vibration and energy_generated. Runs with an error are counted in
// "errors" and left out of the rest.
nlohmann::json cells(const nlohmann::json& runs);

}  // namespace haptic::bench
