#pragma once
// The only way application threads talk to a running servo loop: commands
// go in through a wait-free single-producer queue and are applied by the
// servo thread at a tick boundary; the latest tick comes out through a
// seqlock, so a reader never blocks the servo thread. Stabilizers replaced by
// a swap come back through a second queue and are deleted off the servo
// thread (collect()).
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include <boost/config.hpp>
#include <boost/lockfree/spsc_queue.hpp>

#include "haptic/engine.hpp"

namespace haptic {

// What a display needs of one tick, beyond the TickRecord: the deepest
// contacts, the active stabilizer's signals, and which stabilizer that is.
struct ServoSnapshot {
  static constexpr std::size_t kMaxContacts = 4;
  static constexpr std::size_t kMaxSignals = 8;
  TickRecord tick;
  std::array<Contact, kMaxContacts> contacts{};  // deepest first
  std::size_t contacts_shown = 0;
  std::array<double, kMaxSignals> signals{};     // in the order of the stabilizer's signal_names()
  std::size_t signal_count = 0;
  std::string stabilizer;  // the label of the active stabilizer (set_label / request_swap)
  double blend = 1.0;      // 0 -> 1 during a swap's cross-fade
  std::uint64_t swaps = 0; // swaps the servo thread has applied
  bool running = false;
  std::uint64_t sequence = 0;  // ticks published
};

class BOOST_SYMBOL_VISIBLE ServoChannel {
 public:
  ServoChannel() = default;
  ~ServoChannel();
  ServoChannel(const ServoChannel&) = delete;
  ServoChannel& operator=(const ServoChannel&) = delete;

  // Application side (one producer thread). Each returns false when the
  // queue is full (the command is not taken).
  // `label` (at most 47 bytes kept) names the stabilizer in snapshots once
  // the servo thread has applied the swap.
  bool request_swap(std::unique_ptr<Stabilizer> next, std::string_view label = {});
  // With `from` (the object's material now), the servo thread ramps from it
  // to `material` over the engine's swap_blend_s, as a swap is blended: a
  // stiffer wall under a pressing hand must not step the force. Without, the
  // material changes at the next tick.
  bool request_material(std::size_t object, const Material& material, const Material* from = nullptr);
  bool request_stop();
  // The latest published tick; `sequence` (optional) receives how many ticks
  // have been published.
  TickRecord latest(std::uint64_t* sequence = nullptr) const;
  // The latest published tick with its contacts, signals and stabilizer.
  ServoSnapshot snapshot() const;
  // Names the stabilizer the engine starts with (before the run starts).
  void set_label(std::string_view label) noexcept;
  // Deletes the stabilizers the servo thread has retired. Returns how many.
  // Safe from several application threads (one collects, the others return 0).
  std::size_t collect();

  // Servo side: apply queued commands to the engine (at the tick boundary,
  // before Engine::tick) and publish the tick after it. Never allocate.
  void apply(Engine& engine) noexcept;
  void publish(const Engine& engine) noexcept;
  bool stop_requested() const noexcept { return stop_.load(std::memory_order_acquire); }

  static constexpr std::size_t kLabelBytes = 48;  // with the terminating zero
  // The bytes the seqlock copies: a snapshot flattened.
  struct Packed {
    double values[18] = {};
    std::size_t contact_count = 0;
    std::uint32_t buttons = 0;
    int contact_object[ServoSnapshot::kMaxContacts] = {};
    double contact_values[ServoSnapshot::kMaxContacts][7] = {};  // point, normal, depth
    std::size_t contacts_shown = 0;
    double signals[ServoSnapshot::kMaxSignals] = {};
    std::size_t signal_count = 0;
    double blend = 1.0;
    std::uint64_t swaps = 0;
    bool running = false;
    char label[kLabelBytes] = {};
  };

 private:
  Packed read(std::uint64_t& sequence) const noexcept;
  void retire(std::unique_ptr<Stabilizer> stabilizer) noexcept;

  struct Command {
    enum class Type : std::uint8_t { swap, material, stop } type = Type::stop;
    Stabilizer* stabilizer = nullptr;  // owned while in the queue
    std::size_t object = 0;
    Material material;
    Material from;
    bool ramp = false;
    char label[kLabelBytes] = {};
  };
  // A material on its way from one value to another (servo side).
  struct MaterialRamp {
    std::size_t object = 0;
    Material from, to;
    double elapsed_s = 0.0;
    bool active = false;
  };
  static constexpr std::size_t kMaxRamps = 8;  // more at once: the newest steps
  void start_ramp(Engine& engine, const Command& c) noexcept;
  void advance_ramps(Engine& engine) noexcept;
  static constexpr std::size_t kCapacity = 64;
  boost::lockfree::spsc_queue<Command, boost::lockfree::capacity<kCapacity>> commands_;
  boost::lockfree::spsc_queue<Stabilizer*, boost::lockfree::capacity<kCapacity>> retired_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> collecting_{false};
  // Servo side: the active stabilizer's label and the swaps applied.
  char label_[kLabelBytes] = {};
  std::uint64_t swaps_ = 0;
  std::array<MaterialRamp, kMaxRamps> ramps_{};
  // Seqlock: odd while the servo thread writes `record_`.
  std::atomic<std::uint64_t> sequence_{0};
  Packed record_;
};

}  // namespace haptic
