#pragma once
// Named per-tick signals a component exposes for logs and metrics (an SFA
// offset, an observed energy, a device's true position). Names are fixed when
// the component is built; values are written into caller storage each tick,
// so reading them never allocates.
#include <span>
#include <string>
#include <vector>

#include <boost/config.hpp>

namespace haptic {

class BOOST_SYMBOL_VISIBLE SignalSource {
 public:
  virtual ~SignalSource();
  // Names with units, e.g. "offset_N", "energy_J". Stable for the object's life.
  virtual const std::vector<std::string>& signal_names() const;
  // Writes min(out.size(), signal_names().size()) values into `out`, in
  // the order of signal_names().
  virtual void read_signals(std::span<double> out) const noexcept;
};

}  // namespace haptic
