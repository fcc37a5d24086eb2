// ContactSlots: per-contact state keyed by object index, fixed capacity.
#include <catch2/catch.hpp>

#include "alloc_counter.hpp"
#include "common/contact_slots.hpp"

using haptic::plugins::stabilizers::ContactSlots;

TEST_CASE("slots are keyed by object, claimed once per tick, and released when unseen", "[contact_slots]") {
  ContactSlots<int, 2> slots;
  haptic::test::AllocationScope scope;
  bool fresh = false;
  slots.begin_tick();
  auto* a = slots.claim(4, fresh);
  REQUIRE(a != nullptr);
  CHECK(fresh);
  a->state = 42;
  CHECK(slots.claim(4, fresh) == nullptr);  // same object twice in one tick
  auto* b = slots.claim(9, fresh);
  REQUIRE(b != nullptr);
  CHECK(slots.claim(11, fresh) == nullptr);  // full
  slots.begin_tick();
  a = slots.claim(4, fresh);
  REQUIRE(a != nullptr);
  CHECK_FALSE(fresh);
  CHECK(a->state == 42);
  int released = 0;
  slots.for_each_unseen([&](auto& s) {
    ++released;
    ContactSlots<int, 2>::release(s);
  });
  CHECK(released == 1);
  CHECK(slots.active() == 1);
  slots.begin_tick();
  CHECK(slots.claim(11, fresh) != nullptr);
  CHECK(fresh);
  CHECK(scope.allocations() == 0);
}
