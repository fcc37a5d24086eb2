// The scenes of each claim's most favourable hand (scenes/paper/favourable/,
// written by `haptic claims search --favourable`): each one, benched alone,
// makes its claim hold, so a user who runs it (or watches it in the view)
// sees the claim the search found.
#include <catch2/catch.hpp>

#include <filesystem>

#include "haptic/bench/verdicts/claims.hpp"
#include "test_paths.hpp"

using namespace haptic::bench;
namespace fs = std::filesystem;

TEST_CASE("favourable scenes: each makes its claim hold", "[claims][search][long]") {
  const fs::path dir = haptic::test::source_dir() / "scenes/paper/favourable";
  std::size_t scenes = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path().filename());
    const BenchPlan plan = plan_bench({entry.path().string()}, MatrixRequest{}, haptic::test::registry());
    RunnerOptions ro;
    ro.jobs = 2;
    auto records = run_matrix(plan.scenes, plan.matrix, plan.runs, haptic::test::registry(), ro);
    const auto claims = check_claims(plan.scenes, nlohmann::json{{"runs", std::move(records)}});
    REQUIRE(claims.size() == 1);
    CHECK(claims[0].found);
    CHECK(claims[0].agrees);
    ++scenes;
  }
  CHECK(scenes > 0);
}
