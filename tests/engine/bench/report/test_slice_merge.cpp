// Joining slices: items go back where their slice says, and each way a set
// of files cannot make the whole is an error naming the file.
#include <catch2/catch.hpp>

#include "haptic/bench/report/slice_merge.hpp"
#include "haptic/errors.hpp"

using namespace haptic::bench;

namespace {
// Slice `shard` of a whole of `units` units of two items; item p is the number p.
SliceFile slice_of(const std::string& file, std::size_t units, const Shard& shard) {
  SliceFile s{file, {{"scene", "a.json"}, {"stabilizers", {"none", "sfa"}}}, shard_positions(units, 2, shard), {}};
  for (std::size_t p : s.positions) s.items.push_back(p);
  return s;
}
}  // namespace

TEST_CASE("slice positions: every N-th unit from I - 1, each unit's items together") {
  // Units 1 and 4 of 5 (slice 2 of 3), two items each.
  CHECK(shard_positions(5, 2, Shard{2, 3}) == std::vector<std::size_t>{2, 3, 8, 9});
  CHECK(shard_positions(2, 3, std::nullopt) == std::vector<std::size_t>{0, 1, 2, 3, 4, 5});
  CHECK(shard_positions(2, 3, Shard{3, 3}).empty());  // more slices than units: an empty slice
}

TEST_CASE("slices join in the whole's order, in any order given") {
  const auto joined = join_slices({slice_of("b", 5, {2, 2}), slice_of("a", 5, {1, 2})}, 10, "x merge", "cell", "x");
  REQUIRE(joined.size() == 10);
  for (std::size_t p = 0; p < joined.size(); ++p) CHECK(joined[p] == p);
}

TEST_CASE("a merge that cannot make the whole names the file") {
  const auto a = slice_of("a.json", 5, {1, 2}), b = slice_of("b.json", 5, {2, 2});
  using Catch::Matchers::Equals;
  CHECK_THROWS_WITH(join_slices({}, 10, "x merge", "cell", "X request"), Equals("x merge: no input files"));
  CHECK_THROWS_WITH(join_slices({a, b, a}, 10, "x merge", "cell", "X request"),
                    Equals("x merge: cell 0 appears in more than one input (a.json and a.json); give each slice once"));
  CHECK_THROWS_WITH(join_slices({b}, 10, "x merge", "cell", "X request"),
                    Equals("x merge: 6 of 10 cells are missing (cell 0, 1, 4, 5, 8, 9); give every slice"));
  auto other = b;
  other.file = "c.json";
  other.request["stabilizers"][1] = "tdpa";
  CHECK_THROWS_WITH(join_slices({a, other}, 10, "x merge", "cell", "X request"),
                    Equals("x merge: c.json comes from another X request than a.json (stabilizers.1 differs)"));
  other = b;
  other.request.erase("scene");
  CHECK_THROWS_WITH(join_slices({a, other}, 10, "x merge", "cell", "X request"), Catch::Contains("(scene differs)"));
  other = b;
  other.items.pop_back();
  CHECK_THROWS_WITH(join_slices({a, other}, 10, "x merge", "cell", "X request"),
                    Equals("x merge: b.json holds 3 cells where its slice has 4"));
  CHECK_THROWS_WITH(join_slices({a, b}, 8, "x merge", "cell", "X request"),
                    Equals("x merge: a.json: cell 8 is outside the whole (8 cells)"));
}

TEST_CASE("a slice's recorded shard is read back, and a bad one names the file") {
  CHECK_FALSE(recorded_shard({{"scene", "a.json"}}, "f.json", "x merge").has_value());
  const auto s = recorded_shard({{"shard", "2/8"}}, "f.json", "x merge");
  REQUIRE(s.has_value());
  CHECK(s->index == 2);
  CHECK(s->count == 8);
  CHECK_THROWS_WITH(recorded_shard({{"shard", "0/8"}}, "f.json", "x merge"),
                    Catch::Matchers::Equals("x merge: f.json: its \"shard\" is \"0/8\", not \"I/N\" with 1 <= I <= N "
                                            "(a file of `--shard I/N`?)"));
  CHECK_THROWS_WITH(recorded_shard({{"shard", 2}}, "f.json", "x merge"), Catch::Contains("f.json: its \"shard\" is 2,"));
}
