#include "operator_population.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic::plugins::simulated {
namespace {

// A draw in [0, 1) from the top 53 bits: the same on every standard library.
double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double draw(std::mt19937_64& rng, const ParameterRange& r) {
  const double u = unit_uniform(rng);
  return r.log ? std::exp(std::log(r.lo) + u * (std::log(r.hi) - std::log(r.lo))) : r.lo + u * (r.hi - r.lo);
}

}  // namespace

nlohmann::json sample_operator(const nlohmann::json& hand, const std::string& where, double continuous_force_N,
                               const PopulationRequest& request, PopulationDraw& drawn, const PopulationRanges& p) {
  if (!hand.is_object() || hand.value("type", "") != "hand")
    throw SceneError(where + ": operator population sample " + std::to_string(request.sample) +
                     ": the scene's operator must be a \"hand\" (found " +
                     (hand.is_object() ? "\"" + hand.value("type", std::string("?")) + "\"" : std::string("none")) +
                     ")");
  // One stream per sample, every parameter drawn in a fixed order.
  std::mt19937_64 rng(request.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(request.sample));
  nlohmann::json out = hand;
  out.erase("comment");
  out.erase("description");
  out["comment"] = "operator population sample " + std::to_string(request.sample) + " of seed " +
                   std::to_string(request.seed) + " (docs/operators.md, \"Populations\")";
  out["mass"] = draw(rng, p.hand_mass);
  const bool firm = unit_uniform(rng) < p.firm_grasp_fraction;
  const GraspRanges& g = firm ? p.firm : p.light;
  out["stiffness"] = draw(rng, g.arm_stiffness);
  out["damping"] = draw(rng, g.arm_damping);
  const double kg = draw(rng, g.grip_stiffness);
  out["coupling"] = "grip";
  out["grip_stiffness"] = kg;
  out["grip_damping"] = draw(rng, g.grip_damping);
  out["tremor_amplitude"] = draw(rng, p.tremor_amplitude);
  out["tremor_frequency"] = draw(rng, p.tremor_frequency);
  out["noise"] = draw(rng, p.noise);
  const double landing = draw(rng, p.landing_speed);
  const double press = draw(rng, p.press_fraction) * continuous_force_N;
  const double amplitude = draw(rng, p.cycle_amplitude), rate = draw(rng, p.cycle_rate);
  drawn = PopulationDraw{request.sample, firm, landing, press, amplitude, rate};
  if (out.contains("script") && out["script"].is_array())
    for (auto& segment : out["script"]) {
      if (!segment.is_object()) continue;
      const std::string type = segment.value("type", "");
      if (type == "approach") segment["speed"] = landing;
      if (type == "press" && segment.contains("force") && std::isfinite(press)) segment["force"] = press;
      if (type == "cycles") {
        segment["amplitude"] = amplitude;
        segment["frequency"] = rate;
      }
    }
  return out;
}

}  // namespace haptic::plugins::simulated
