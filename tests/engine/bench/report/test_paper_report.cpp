// The reproduction report's text: a row per claim, the verdicts and counts
// of the claim check itself, and the search's region beside each.
#include <catch2/catch.hpp>

#include <sstream>

#include "haptic/bench/report/paper_report.hpp"
#include "haptic/bench/verdicts/claims.hpp"
#include "test_paths.hpp"

using namespace haptic::bench;

TEST_CASE("report: the markdown carries every claim with the claim check's verdicts and its region", "[claims][report]") {
  const std::string scene = (haptic::test::source_dir() / "tests/fixtures/scenes/claims/search.json").string();
  PaperReportOptions o;
  o.operators = 3;
  o.points = 4;
  o.jobs = 2;
  const PaperReport r = paper_report({scene}, {}, haptic::test::registry(), o);
  CHECK(r.claims == 3);
  CHECK(r.run == 3);

  MatrixRequest request;
  request.operators = 3;
  const BenchPlan plan = plan_bench({scene}, request, haptic::test::registry());
  RunnerOptions ro;
  auto records = run_matrix(plan.scenes, plan.matrix, plan.runs, haptic::test::registry(), ro);
  const auto claims = check_claims(plan.scenes, nlohmann::json{{"runs", std::move(records)}});
  std::size_t agree = 0;
  for (const auto& c : claims) {
    agree += c.agrees;
    INFO(c.label);
    // Its row: the label, the own hand's figure, the verdict, the share, the region.
    const std::string row = "| " + c.scene + " | " + c.label + " | " + c.paper + " | " + c.measured + " | " +
                            (c.agrees ? "yes" : "NO") + " | ";
    CHECK_THAT(r.markdown, Catch::Contains(row));
  }
  CHECK(r.agree == agree);
  CHECK_THAT(r.markdown, Catch::Contains(std::to_string(agree) + " of 3 claims agree"));
  CHECK_THAT(r.markdown, Catch::Contains("holds at "));
  CHECK_THAT(r.html, Catch::Contains("<table id=\"claims\">"));
  CHECK_THAT(r.html, !Catch::Contains("http"));  // self-contained: no network resource
}
