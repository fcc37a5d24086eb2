#pragma once
// The capability of a device that plays recorded input (the replay device):
// Device::recorded_input() returns it. Once read() has failed because the
// input is used up, input_ended() is true and the engine stops with zero
// force and no fault, as at the end of a run's duration.
#include <boost/config.hpp>

namespace haptic {

class BOOST_SYMBOL_VISIBLE RecordedInput {
 public:
  virtual ~RecordedInput();
  virtual bool input_ended() const noexcept = 0;
};

}  // namespace haptic
