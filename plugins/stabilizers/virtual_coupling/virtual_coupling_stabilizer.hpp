#pragma once
// Virtual coupling (Colgate, Stanley & Brown 1995; Adams & Hannaford 1999):
// the device is tied by a spring-damper (k_c, b_c) to a simulated tool that
// the VE constrains, one CoupledTool per contact along its normal, keyed by
// the contact's object index. On a rigid wall the device feels k_c, b_c: the
// displayed stiffness is capped at k_c, and the coupling is passive when
// k_c <= 2*(b_m - b_c)/(T + 2*tau). Tangential motion is left to the
// collision backend's proxy. A contact's tool is dropped when the backend no
// longer reports the object (a massless tool then carries no force).
#include <array>
#include <string>
#include <vector>

#include "common/contact_slots.hpp"
#include "coupled_tool.hpp"
#include "haptic/stabilizer.hpp"

namespace haptic::plugins::virtual_coupling {

class VirtualCouplingStabilizer final : public Stabilizer {
 public:
  explicit VirtualCouplingStabilizer(const CouplingParameters& parameters);
  Eigen::Vector3d compute(const TickInput& in) noexcept override;
  void reset() override;
  const std::vector<std::string>& signal_names() const override;
  void read_signals(std::span<double> out) const noexcept override;
  const CouplingParameters& parameters() const { return p_; }

 private:
  CouplingParameters p_;
  stabilizers::ContactSlots<CoupledTool> slots_;
  std::vector<std::string> names_;
  // penetration_m, tool_penetration_m, force_N, coupling_stiffness_N_per_m, contacts
  std::array<double, 5> values_{};
};

}  // namespace haptic::plugins::virtual_coupling
