#pragma once
// Operator populations: N plausible human hands drawn deterministically from
// a seed, each a plain `hand` operator section (docs/operators.md,
// "Populations", gives every range and its source). Sample 0 is the scene's
// own hand, unchanged; samples 1 .. N-1 replace the hand's parameters and
// the numbers of its script (landing speed, press force, cycles) with draws.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "haptic/simulation.hpp"

namespace haptic::plugins::simulated {

struct ParameterRange {
  double lo = 0, hi = 0;
  bool log = false;  // log-uniform (scale parameters) rather than uniform
};

// One grasp: the arm towards the reference and the grip on the handle.
struct GraspRanges {
  ParameterRange arm_stiffness, arm_damping;    // k_h (N/m), b_h (N*s/m)
  ParameterRange grip_stiffness, grip_damping;  // k_g (N/m), b_g (N*s/m)
};

// docs/operators.md, "Populations", gives each range's source.
struct PopulationRanges {
  ParameterRange hand_mass{0.08, 0.6, true};  // kg, hand and arm seen at the stylus
  double firm_grasp_fraction = 0.5;           // share of firm grasps
  GraspRanges light{{50.0, 300.0, true}, {3.0, 10.0, true}, {200.0, 600.0, true}, {0.5, 2.0, true}};
  GraspRanges firm{{200.0, 1000.0, true}, {8.0, 30.0, true}, {500.0, 2000.0, true}, {1.5, 6.0, true}};
  ParameterRange landing_speed{0.02, 0.3, true};         // m/s, the approach's speed
  ParameterRange press_fraction{0.3, 0.9, false};        // press force / the device's continuous force
  ParameterRange cycle_amplitude{0.3e-3, 1.5e-3, true};  // m
  ParameterRange cycle_rate{0.3, 2.0, true};             // Hz
  ParameterRange tremor_amplitude{0.005, 0.03, false};   // N, force tremor while pressing (judgement)
  ParameterRange tremor_frequency{8.0, 12.0, false};     // Hz
  ParameterRange noise{0.0, 0.02, false};                // N rms
};

// The hand of sample `index` of the population drawn from `seed`. `hand` is
// the scene's operator section (type "hand"); `continuous_force_N` scales
// the press forces. Returns the section to build and, in `draw`, what was
// drawn beside the hand's parameters. Throws SceneError naming `where` when
// the operator is not a hand.
nlohmann::json sample_operator(const nlohmann::json& hand, const std::string& where, double continuous_force_N,
                               const PopulationRequest& request, PopulationDraw& draw,
                               const PopulationRanges& ranges = {});

}  // namespace haptic::plugins::simulated
