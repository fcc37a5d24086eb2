#pragma once
// The view of a running engine: ticks come from the ServoChannel's seqlock,
// commands go into its queue. Built on the application thread before the
// run; then only the server's thread calls it (finish() excepted).
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include <boost/config.hpp>

#include "haptic/engine.hpp"
#include "haptic/registry.hpp"
#include "haptic/scene.hpp"
#include "haptic/servo_channel.hpp"
#include "haptic/view/messages.hpp"
#include "haptic/view/view_source.hpp"

namespace haptic::view {

// The stiffest object a page may set, N/m (1000 N/mm: far beyond any
// impedance device's Z-width, so only a typo is refused).
inline constexpr double kMaxStiffness_N_per_m = 1e6;

class BOOST_SYMBOL_VISIBLE LiveSource final : public ViewSource {
 public:
  // Scans the registry for the stabilizers a page may choose, and labels
  // the channel's stabilizer with the scene's.
  LiveSource(const Scene& scene, PluginRegistry& registry, ServoChannel& channel, Engine& engine);

  nlohmann::json scene() const override;
  nlohmann::json tick() override;
  nlohmann::json command(const nlohmann::json& message, std::vector<nlohmann::json>& broadcast) override;
  void poll(double elapsed_s, std::vector<nlohmann::json>& broadcast) override;
  std::filesystem::path mesh_file(std::size_t index) const override;

  // The run has ended (any thread): ticks then say so, with the reason.
  void finish(const std::string& fault);

 private:
  nlohmann::json swap(const nlohmann::json& message);
  nlohmann::json stiffness(const nlohmann::json& message, std::vector<nlohmann::json>& broadcast);

  struct PendingSwap {
    nlohmann::json id;
    std::uint64_t swap = 0;  // the channel's swap count once applied
    std::string stabilizer;
    double force_before_N = 0.0;
    double taken_at_s = -1.0;
  };
  struct PendingMaterial {
    nlohmann::json id;
    std::uint64_t after_sequence = 0;  // the result waits for this tick
    std::size_t object = 0;
    double stiffness_before = 0.0, stiffness_after = 0.0;
    double force_before_N = 0.0, penetration_before_m = 0.0;
  };

  Scene scene_;
  PluginRegistry& registry_;
  ServoChannel& channel_;
  DeviceInfo device_;
  SceneSummary summary_;
  double blend_s_ = 0.0;
  std::vector<std::vector<std::string>> signal_names_;  // per swap count
  std::vector<PendingSwap> swaps_;
  std::vector<PendingMaterial> materials_;
  std::atomic<bool> ended_{false};
  std::string fault_;  // written before ended_ is set
};

}  // namespace haptic::view
