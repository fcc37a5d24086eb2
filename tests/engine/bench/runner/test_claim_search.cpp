// Where a claim holds: the search's space read from the scene, its Latin
// hypercube, and the region it reports checked against independent runs:
// each most favourable hand, written as a scene of its own and benched
// alone, gives the verdict the search found there.
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

#include "haptic/bench/runner/claim_search.hpp"
#include "haptic/errors.hpp"
#include "test_paths.hpp"

using namespace haptic::bench;
namespace fs = std::filesystem;

namespace {
fs::path fixture() { return haptic::test::source_dir() / "tests/fixtures/scenes/claims/search.json"; }
}  // namespace

TEST_CASE("claim search: the space comes from the scene's _search, with units and ranges", "[claims][search]") {
  const BenchScene b = load_bench_scene(fixture(), {});
  const SearchSpace space = search_space(b);
  REQUIRE(space.parameters.size() == 2);
  CHECK(space.points == 6);
  CHECK(space.parameters[0].lo == Approx(0.02));
  CHECK(space.parameters[0].hi == Approx(0.3));
  CHECK(space.parameters[0].log);
  CHECK(space.parameters[0].at(0.5) == Approx(std::sqrt(0.02 * 0.3)));  // log: the geometric middle
  CHECK(space.parameters[1].at(0.5) == Approx(0.9));
  SearchParameter cycles{"cycles", {"operator.script.3.count"}, "", 1, 20, false, true};
  CHECK(cycles.at(0.0) == 1);
  CHECK(cycles.at(0.9999) == 20);
  BenchScene none = b;
  none.scene.resolved.erase("_search");
  CHECK_THROWS_WITH(search_space(none), Catch::Contains("search.json: _search: the scene has no \"_search\" section"));
  BenchScene bad = b;
  bad.scene.resolved["_search"]["parameters"][1]["range"] = {"1.5 N", "0.3 N"};
  CHECK_THROWS_WITH(search_space(bad), Catch::Contains("_search.parameters.1.range: expected low < high"));
}

TEST_CASE("claim search: every region is what the hands found, and each favourable hand reproduces it alone",
          "[claims][search]") {
  const BenchScene b = load_bench_scene(fixture(), {});
  const SearchSpace space = search_space(b);
  SearchOptions o;
  o.jobs = 2;
  const auto regions = search_claims(b, fixture(), haptic::test::registry(), o);
  REQUIRE(regions.size() == 3);
  for (const auto& r : regions) {
    INFO(r.claim.label);
    REQUIRE(r.points == 6);
    // A Latin hypercube: each parameter takes one value in each sixth of its range.
    for (std::size_t k = 0; k < space.parameters.size(); ++k) {
      std::set<int> strata;
      const auto& p = space.parameters[k];
      for (const auto& v : r.values) {
        const double u = p.log ? std::log(v[k] / p.lo) / std::log(p.hi / p.lo) : (v[k] - p.lo) / (p.hi - p.lo);
        strata.insert(static_cast<int>(u * 6));
      }
      CHECK(strata.size() == 6);
    }
    std::size_t holding = 0;
    for (std::size_t i = 0; i < r.points; ++i) {
      CHECK(r.holds[i] == (r.score[i] >= 0));  // the margin says the verdict
      holding += r.holds[i];
    }
    CHECK(r.holding == holding);
    for (std::size_t k = 0; k < space.parameters.size(); ++k)
      for (std::size_t i = 0; i < r.points; ++i)
        if (r.holds[i]) {
          CHECK(r.values[i][k] >= r.region_lo[k]);
          CHECK(r.values[i][k] <= r.region_hi[k]);
        }
  }
  const fs::path dir = fs::temp_directory_path() / "haptic_claim_search_test";
  fs::remove_all(dir);
  const auto files = write_favourable_scenes(regions, b, fixture(), space, dir);
  std::size_t somewhere = 0;
  for (const auto& r : regions) somewhere += r.holding > 0;
  REQUIRE(files.size() == somewhere);
  for (const auto& f : files) {
    INFO(f);
    MatrixRequest request;
    const BenchPlan plan = plan_bench({f.string()}, request, haptic::test::registry());
    RunnerOptions ro;
    auto records = run_matrix(plan.scenes, plan.matrix, plan.runs, haptic::test::registry(), ro);
    const auto claims = check_claims(plan.scenes, nlohmann::json{{"runs", records}});
    REQUIRE(claims.size() == 1);
    CHECK(claims[0].found);
    CHECK(claims[0].agrees);
  }
}
