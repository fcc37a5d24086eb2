#pragma once
// The units of a bench run record. The records keep the names the claims,
// the cells and the users' scripts read (`displayed_stiffness`, in SI), and
// the report states each numeric field's SI unit once, under "units", so
// that the rule is the same everywhere: the per-tick log puts the unit in
// the column's name (`fx_N`), a record's schema says it (docs/metrics.md).
#include <nlohmann/json.hpp>

namespace haptic::bench {

// {field: SI unit} for every numeric field of a run record ("1" for counts,
// indices and ratios); fields of the "objects" and "operator" entries as
// "objects.rate_hardness", "operator.landing_speed".
const nlohmann::json& run_record_units();

}  // namespace haptic::bench
