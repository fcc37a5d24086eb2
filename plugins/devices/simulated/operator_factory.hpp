#pragma once
// Builds the operator a scene's "operator" section describes, after checking
// it (unknown keys, types, units, ranges): every SceneError names the
// section's file and JSON path. The format is in docs/operators.md.
#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "operator_model.hpp"

namespace haptic::plugins::simulated {

// `spec` may be null or JSON null: no operator (the handle is free).
// `handle_start_m` is the device's initial position (default reference start).
std::unique_ptr<OperatorModel> make_operator(const nlohmann::json* spec, const std::string& where,
                                             const Eigen::Vector3d& handle_start_m, std::uint64_t seed);

}  // namespace haptic::plugins::simulated
