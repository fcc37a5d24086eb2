// Items finished out of order reach the consumer in index order, holding
// only those that came early, on one thread or several.
#include <catch2/catch.hpp>

#include <vector>

#include "haptic/bench/runner/in_order.hpp"
#include "haptic/bench/runner/parallel_for.hpp"

using namespace haptic::bench;

TEST_CASE("in order: an item that finishes early waits for those before it, and only it waits", "[bench][stream]") {
  std::vector<int> seen;
  InOrder<int> in_order([&seen](int&& v) { seen.push_back(v); });
  in_order.deliver(2, 20);
  in_order.deliver(1, 10);
  CHECK(seen.empty());
  CHECK(in_order.waiting() == 2);
  in_order.deliver(0, 0);  // releases 1 and 2 behind it
  CHECK(seen == std::vector<int>{0, 10, 20});
  CHECK(in_order.waiting() == 0);
  in_order.deliver(4, 40);
  in_order.deliver(3, 30);
  CHECK(seen == std::vector<int>{0, 10, 20, 30, 40});
  CHECK(in_order.delivered() == 5);
}

TEST_CASE("in order: items of four threads reach the consumer as 0, 1, 2, ...", "[bench][stream]") {
  constexpr std::size_t n = 2000;
  std::vector<std::size_t> seen;
  InOrder<std::size_t> in_order([&seen](std::size_t&& v) { seen.push_back(v); });
  parallel_for(n, 4, [&](std::size_t i) { in_order.deliver(i, std::size_t{i}); });
  REQUIRE(seen.size() == n);
  for (std::size_t i = 0; i < n; ++i) REQUIRE(seen[i] == i);
  CHECK(in_order.waiting() == 0);
}
