// ContactSlots: per-contact state keyed by object index, fixed capacity.
#include <catch2/catch.hpp>

#include "alloc_counter.hpp"
#include "common/contact_slots.hpp"

#include <algorithm>
#include <vector>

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
    slots.release(s);
  });
  CHECK(released == 1);
  CHECK(slots.active() == 1);
  slots.begin_tick();
  CHECK(slots.claim(11, fresh) != nullptr);
  CHECK(fresh);
  CHECK(scope.allocations() == 0);
}

TEST_CASE("slots are visited in index order and a freed slot is the next one claimed", "[contact_slots]") {
  ContactSlots<int, 64> slots;
  bool fresh = false;
  slots.begin_tick();
  for (int object = 100; object < 164; ++object) {
    auto* s = slots.claim(object, fresh);
    REQUIRE(s != nullptr);
    s->state = object;
  }
  CHECK(slots.active() == 64);
  CHECK(slots.claim(500, fresh) == nullptr);  // full at 64
  CHECK(slots.claim(-1, fresh) == nullptr);   // no object index
  // Next tick only objects 163 and 101 come back: the 62 others are unseen,
  // visited in slot order; 102 and 140 are released.
  slots.begin_tick();
  REQUIRE(slots.claim(163, fresh) != nullptr);
  REQUIRE(slots.claim(101, fresh) != nullptr);
  std::vector<int> unseen;
  slots.for_each_unseen([&](auto& s) {
    unseen.push_back(s.state);
    if (s.object == 102 || s.object == 140) slots.release(s);
  });
  REQUIRE(unseen.size() == 62);
  CHECK(unseen.front() == 100);
  CHECK(unseen[1] == 102);
  CHECK(unseen.back() == 162);
  CHECK(std::is_sorted(unseen.begin(), unseen.end()));
  CHECK(slots.active() == 62);
  // The lowest free slot first: 102's (slot 2), then 140's (slot 40).
  std::vector<int> order;
  slots.for_each_active([&](const auto& s) { order.push_back(s.object); });
  CHECK(order[2] == 103);
  auto* a = slots.claim(7, fresh);
  REQUIRE(a != nullptr);
  CHECK(fresh);
  CHECK(a->state == 0);  // default-constructed
  order.clear();
  slots.for_each_active([&](const auto& s) { order.push_back(s.object); });
  CHECK(order[2] == 7);
  CHECK(order[39] == 139);
  CHECK(order[40] == 141);
  slots.clear();
  CHECK(slots.active() == 0);
  CHECK(slots.claim(163, fresh) != nullptr);
  CHECK(fresh);
}
