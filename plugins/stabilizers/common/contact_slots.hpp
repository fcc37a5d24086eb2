#pragma once
// Per-contact state of a stabilizer, keyed by the contact's object index, in
// fixed storage: claiming, finding and releasing a slot never allocates, so
// it can run inside Stabilizer::compute(). Which slots are held and which
// were claimed this tick are bit masks, so a tick's work grows with the
// contacts held, not with the capacity (slots are still visited in index
// order, as a scan of them all would).
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

namespace haptic::plugins::stabilizers {

template <class State, std::size_t Capacity = 32>
class ContactSlots {
  static_assert(Capacity >= 1 && Capacity <= 64, "the slot masks are 64 bits");
  using Mask = std::uint64_t;
  static constexpr Mask kAll = Capacity == 64 ? ~Mask{0} : (Mask{1} << Capacity) - 1;

 public:
  struct Slot {
    int object = -1;  // -1 = free
    State state{};
  };

  static constexpr std::size_t capacity() { return Capacity; }

  // Start of a tick: no slot has been seen yet.
  void begin_tick() noexcept { seen_ = 0; }

  // The slot of `object` (an object index, >= 0) for this tick. `fresh` is
  // set when the slot was free (its state is then default-constructed).
  // Returns nullptr when the object already claimed its slot this tick (a
  // second contact with the same object), when every slot is taken, and for
  // a negative index.
  Slot* claim(int object, bool& fresh) noexcept {
    fresh = false;
    if (object < 0) return nullptr;
    for (Mask m = held_; m != 0; m &= m - 1) {
      const int i = std::countr_zero(m);
      Slot& s = slots_[static_cast<std::size_t>(i)];
      if (s.object != object) continue;
      const Mask bit = Mask{1} << i;
      if (seen_ & bit) return nullptr;
      seen_ |= bit;
      return &s;
    }
    const Mask free = ~held_ & kAll;
    if (free == 0) return nullptr;
    const int i = std::countr_zero(free);
    Slot& s = slots_[static_cast<std::size_t>(i)];
    s.object = object;
    s.state = State{};
    held_ |= Mask{1} << i;
    seen_ |= Mask{1} << i;
    fresh = true;
    return &s;
  }

  // Calls f(slot) for every held slot no contact claimed this tick; f may
  // release the slot it is given.
  template <class F>
  void for_each_unseen(F&& f) noexcept {
    for (Mask m = held_ & ~seen_; m != 0; m &= m - 1) f(slots_[static_cast<std::size_t>(std::countr_zero(m))]);
  }
  template <class F>
  void for_each_active(F&& f) const noexcept {
    for (Mask m = held_; m != 0; m &= m - 1) f(slots_[static_cast<std::size_t>(std::countr_zero(m))]);
  }

  // Frees `s`, a slot of this set.
  void release(Slot& s) noexcept {
    const Mask bit = Mask{1} << (&s - slots_.data());
    s.object = -1;
    held_ &= ~bit;
    seen_ &= ~bit;
  }
  void clear() noexcept {
    for (auto& s : slots_) s.object = -1;
    held_ = seen_ = 0;
  }
  std::size_t active() const noexcept { return static_cast<std::size_t>(std::popcount(held_)); }

 private:
  std::array<Slot, Capacity> slots_{};
  Mask held_ = 0;  // bit i: slots_[i] belongs to an object
  Mask seen_ = 0;  // bit i: slots_[i] was claimed this tick
};

}  // namespace haptic::plugins::stabilizers
