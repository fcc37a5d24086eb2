#pragma once
// The only way application threads talk to a running servo loop: commands
// go in through a wait-free single-producer queue and are applied by the
// servo thread at a tick boundary; the latest tick comes out through a
// seqlock, so a reader never blocks the servo thread. Stabilizers replaced by
// a swap come back through a second queue and are deleted off the servo
// thread (collect()).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include <boost/config.hpp>
#include <boost/lockfree/spsc_queue.hpp>

#include "haptic/engine.hpp"

namespace haptic {

class BOOST_SYMBOL_VISIBLE ServoChannel {
 public:
  ServoChannel() = default;
  ~ServoChannel();
  ServoChannel(const ServoChannel&) = delete;
  ServoChannel& operator=(const ServoChannel&) = delete;

  // Application side (one producer thread). Each returns false when the
  // queue is full (the command is not taken).
  bool request_swap(std::unique_ptr<Stabilizer> next);
  bool request_material(std::size_t object, const Material& material);
  bool request_stop();
  // The latest published tick; `sequence` (optional) receives how many ticks
  // have been published.
  TickRecord latest(std::uint64_t* sequence = nullptr) const;
  // Deletes the stabilizers the servo thread has retired. Returns how many.
  std::size_t collect();

  // Servo side: apply queued commands to the engine (at the tick boundary,
  // before Engine::tick) and publish the tick after it. Never allocate.
  void apply(Engine& engine) noexcept;
  void publish(const TickRecord& record) noexcept;
  bool stop_requested() const noexcept { return stop_.load(std::memory_order_acquire); }

  // The bytes the seqlock copies: a TickRecord flattened.
  struct Packed {
    double values[18] = {};
    std::size_t contact_count = 0;
    std::uint32_t buttons = 0;
  };

 private:
  void retire(std::unique_ptr<Stabilizer> stabilizer) noexcept;

  struct Command {
    enum class Type : std::uint8_t { swap, material, stop } type = Type::stop;
    Stabilizer* stabilizer = nullptr;  // owned while in the queue
    std::size_t object = 0;
    Material material;
  };
  static constexpr std::size_t kCapacity = 64;
  boost::lockfree::spsc_queue<Command, boost::lockfree::capacity<kCapacity>> commands_;
  boost::lockfree::spsc_queue<Stabilizer*, boost::lockfree::capacity<kCapacity>> retired_;
  std::atomic<bool> stop_{false};
  // Seqlock: odd while the servo thread writes `record_`.
  std::atomic<std::uint64_t> sequence_{0};
  Packed record_;
};

}  // namespace haptic
