#pragma once
// Per-contact state of a stabilizer, keyed by the contact's object index, in
// fixed storage: claiming, finding and releasing a slot never allocates, so
// it can run inside Stabilizer::compute().
#include <array>
#include <cstddef>

namespace haptic::plugins::stabilizers {

template <class State, std::size_t Capacity = 32>
class ContactSlots {
 public:
  struct Slot {
    int object = -1;    // -1 = free
    bool seen = false;  // claimed by a contact during the current tick
    State state{};
  };

  static constexpr std::size_t capacity() { return Capacity; }

  // Start of a tick: no slot has been seen yet.
  void begin_tick() noexcept {
    for (auto& s : slots_) s.seen = false;
  }

  // The slot of `object` for this tick. `fresh` is set when the slot was free
  // (its state is then default-constructed). Returns nullptr when the object
  // already claimed its slot this tick (a second contact with the same
  // object) or when every slot is taken.
  Slot* claim(int object, bool& fresh) noexcept {
    fresh = false;
    Slot* free_slot = nullptr;
    for (auto& s : slots_) {
      if (s.object == object) {
        if (s.seen) return nullptr;
        s.seen = true;
        return &s;
      }
      if (s.object < 0 && free_slot == nullptr) free_slot = &s;
    }
    if (free_slot == nullptr) return nullptr;
    free_slot->object = object;
    free_slot->seen = true;
    free_slot->state = State{};
    fresh = true;
    return free_slot;
  }

  // Calls f(slot) for every held slot no contact claimed this tick.
  template <class F>
  void for_each_unseen(F&& f) noexcept {
    for (auto& s : slots_)
      if (s.object >= 0 && !s.seen) f(s);
  }
  template <class F>
  void for_each_active(F&& f) const noexcept {
    for (const auto& s : slots_)
      if (s.object >= 0) f(s);
  }

  static void release(Slot& s) noexcept {
    s.object = -1;
    s.seen = false;
  }
  void clear() noexcept {
    for (auto& s : slots_) release(s);
  }
  std::size_t active() const noexcept {
    std::size_t n = 0;
    for (const auto& s : slots_) n += s.object >= 0 ? 1 : 0;
    return n;
  }

 private:
  std::array<Slot, Capacity> slots_{};
};

}  // namespace haptic::plugins::stabilizers
