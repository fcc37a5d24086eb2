#pragma once
// Builds the operator a scene's "operator" section describes, after checking
// it (unknown keys, types, units, ranges): every SceneError names the
// section's file and JSON path. The format is in docs/operators.md.
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "haptic/simulation.hpp"
#include "operator_model.hpp"

namespace haptic::plugins::simulated {

// `spec` may be null or JSON null: no operator (the handle is free).
// `handle_start_m` is the device's initial position (default reference start).
std::unique_ptr<OperatorModel> make_operator(const nlohmann::json* spec, const std::string& where,
                                             const Eigen::Vector3d& handle_start_m, std::uint64_t seed);

// The segments of a hand's script as the verdicts read them: press, hold,
// cycles and drag mean to stay in contact, a hold right after a press
// continues it, and after the script ("end") the reference holds still in
// contact. Empty for an operator without a script. Call after make_operator
// has checked the section; `op` is what it made (a hand adds each segment's
// plan: its summary and duration).
std::vector<OperatorSegment> describe_script(const nlohmann::json& spec, const OperatorModel* op);

// The key a path inside an operator section names ("grip_damping",
// "script.2.depth", "force.1": one element of a vector key), or none.
std::optional<ConfigKey> operator_key(const nlohmann::json& spec, std::string_view path);

}  // namespace haptic::plugins::simulated
