#include "operator_model.hpp"

namespace haptic::plugins::simulated {

OperatorModel::~OperatorModel() = default;

const std::vector<std::string>& OperatorModel::signal_names() const {
  static const std::vector<std::string> none;
  return none;
}

}  // namespace haptic::plugins::simulated
