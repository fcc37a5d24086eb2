// Out-of-line destructors and defaults of the interfaces, so their vtables
// and type information live once, in the core library.
#include "haptic/collision.hpp"
#include "haptic/device.hpp"
#include "haptic/errors.hpp"
#include "haptic/own_scheduler.hpp"
#include "haptic/recorded_input.hpp"
#include "haptic/simulation.hpp"
#include "haptic/plugin.hpp"
#include "haptic/signals.hpp"
#include "haptic/stabilizer.hpp"

namespace haptic {

SignalSource::~SignalSource() = default;
const std::vector<std::string>& SignalSource::signal_names() const {
  static const std::vector<std::string> none;
  return none;
}
void SignalSource::read_signals(std::span<double>) const noexcept {}

Device::~Device() = default;
std::string Device::last_error() const { return {}; }
Simulation* Device::simulation() noexcept { return nullptr; }
const RecordedInput* Device::recorded_input() const noexcept { return nullptr; }
OwnScheduler* Device::own_scheduler() noexcept { return nullptr; }

Simulation::~Simulation() = default;
bool Simulation::energy(EnergyBalance&) const noexcept { return false; }
void Simulation::set_operator(const nlohmann::json&, const std::string& where, const PopulationRequest& request) {
  if (request.sample > 0)
    throw SceneError(where + ": operator population sample " + std::to_string(request.sample) +
                     ": this simulated device has no operator to draw");
}
const OperatorDescription& Simulation::operator_description() const {
  static const OperatorDescription none;
  return none;
}
int Simulation::operator_segment() const noexcept { return -1; }
std::optional<ConfigKey> Simulation::operator_key(std::string_view) const { return std::nullopt; }
Eigen::Vector3d Simulation::initial_position() const { return Eigen::Vector3d::Zero(); }

RecordedInput::~RecordedInput() = default;
OwnScheduler::~OwnScheduler() = default;

CollisionBackend::~CollisionBackend() = default;
Stabilizer::~Stabilizer() = default;

const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::device: return "device";
    case PluginKind::collision: return "collision";
    case PluginKind::stabilizer: return "stabilizer";
  }
  return "unknown";
}

}  // namespace haptic
