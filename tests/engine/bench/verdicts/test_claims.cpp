// The paper's claims read against a report: the definitions, the scene's
// own hand against the population's share, rankings judged by a Weber
// fraction, the device-limit flags, §IX's comparison of approaches, and a
// table that fits a terminal and counts only what was run.
#include <catch2/catch.hpp>

#include <sstream>

#include "haptic/bench/report/table.hpp"
#include "haptic/bench/verdicts/claims.hpp"
#include "haptic/errors.hpp"

using namespace haptic::bench;
using nlohmann::json;

namespace {

json run(const std::string& stabilizer, double k, int sample, json fields) {
  json r = {{"scene", "s"}, {"stabilizer", stabilizer}, {"desired_stiffness", k},
            {"desired_stiffness_from_scene", false}, {"operator_sample", sample}, {"seed", 1},
            {"stable", true}, {"instability", "none"}, {"flags", json::array()}};
  for (auto& [key, v] : fields.items()) r[key] = v;
  return r;
}

BenchScene scene(json claims) {
  BenchScene b;
  b.file = "s.json";
  b.scene.name = "s";
  b.claims = std::move(claims);
  return b;
}

std::vector<ClaimResult> check(json claims, json runs) {
  return check_claims({scene(std::move(claims))}, json{{"runs", std::move(runs)}});
}

}  // namespace

TEST_CASE("claims: every definition has the seed's words and a measure, and an unknown one is refused with a hint",
          "[claims]") {
  for (const auto& d : claim_definitions()) {
    INFO(d.id);
    CHECK(std::string(d.seed_words).size() > 20);
    CHECK(std::string(d.where).find("§") != std::string::npos);
    CHECK(!std::string(d.measure).empty());
    CHECK(!std::string(d.why).empty());
  }
  CHECK_THROWS_WITH(check(json::array({{{"definition", "first_touch_ratehardness"}, {"stabilizer", "x"}}}), json::array()),
                    Catch::Contains("s.json: _claims.0.definition: unknown claim definition "
                                    "\"first_touch_ratehardness\"; did you mean \"first_touch_rate_hardness\"?"));
  CHECK_THROWS_WITH(check(json::array({{{"stabilizer", "x"}}}), json::array()),
                    Catch::Contains("s.json: _claims.0: a claim names its \"definition\""));
}

TEST_CASE("claims: `agrees` is the scene's own hand, `holds for` the share of the cell", "[claims]") {
  const json rows = json::array({{{"definition", "first_touch_rate_hardness"}, {"stabilizer", "esfa"},
                                  {"stiffness", 5000.0}, {"near", "5 N/mm"}, {"tolerance", 0.1}}});
  // The scene's hand (sample 0) rebounds into k_v; two of the three drawn hands show k_de.
  json runs = json::array({run("esfa", 5000, 1, {{"first_touch_rate_hardness", 5000.0}}),
                           run("esfa", 5000, 0, {{"first_touch_rate_hardness", 800.0}}),
                           run("esfa", 5000, 2, {{"first_touch_rate_hardness", 4900.0}}),
                           run("esfa", 5000, 3, {{"first_touch_rate_hardness", 3000.0}})});
  const auto r = check(rows, runs);
  REQUIRE(r.size() == 1);
  CHECK(r[0].found);
  CHECK_FALSE(r[0].agrees);
  CHECK(r[0].measured == "800");  // no unit asked for: the SI number
  CHECK(r[0].runs == 4);
  CHECK(r[0].holds == 2);
  CHECK(r[0].label == "esfa 5 N/mm: first-touch H_R = k_de");
}

TEST_CASE("claims: a stable run the device's limits decided does not hold a stability claim", "[claims]") {
  const json rows = json::array({{{"definition", "stable"}, {"stabilizer", "sfa"}, {"stiffness", 10000.0}}});
  json limited = run("sfa", 10000, 0, {});
  limited["flags"] = {"force_limited"};
  const auto r = check(rows, json::array({limited, run("sfa", 10000, 1, {})}));
  CHECK_FALSE(r[0].agrees);
  CHECK(r[0].measured == "stable, force_limited");
  CHECK(r[0].holds == 1);
}

TEST_CASE("claims: walls count as ranked only when each step exceeds the Weber fraction", "[claims]") {
  const json rows = json::array({{{"definition", "ranked"}, {"stabilizer", "sfa"}, {"stiffness", "scene"},
                                  {"metric", "objects.displayed_stiffness"}, {"unit", "N/mm"}}});
  auto walls = [](double step) {
    json objects = json::array();
    double k = 800.0;
    for (double desired : {500.0, 2000.0, 3500.0, 5000.0}) {
      objects.push_back({{"desired_stiffness", desired}, {"displayed_stiffness", k}});
      k *= step;
    }
    json r = run("sfa", 0, 0, {{"objects", objects}});
    r["desired_stiffness"] = nullptr;
    r["desired_stiffness_from_scene"] = true;
    return r;
  };
  // In order, but 1 % apart (the old check counted it): not something a person tells apart.
  auto r = check(rows, json::array({walls(1.01)}));
  CHECK(r[0].found);
  CHECK_FALSE(r[0].agrees);
  CHECK(r[0].measured == "steps 1.01x (>1.22x)");
  CHECK_FALSE(check(rows, json::array({walls(1.21)}))[0].agrees);
  CHECK(check(rows, json::array({walls(1.23)}))[0].agrees);
  CHECK(kStiffnessWeberFraction == 0.22);
}

TEST_CASE("claims: §IX holds when only SFA forms display 3 N/mm on both measures, stably", "[claims]") {
  const json rows = json::array({{{"definition", "only_sfa_displays"}, {"family", {"sfa", "esfa"}},
                                  {"at_least", "3 N/mm"}}});
  const json shows = {{"first_touch_rate_hardness", 3000.0}, {"displayed_stiffness", 2999.9999999999995}};
  const json soft = {{"first_touch_rate_hardness", 3000.0}, {"displayed_stiffness", 800.0}};
  json spring_unstable = run("none", 3000, 0, shows);
  spring_unstable["stable"] = false;
  // The plain spring displays 3 N/mm stably too: the claim does not hold.
  auto r = check(rows, json::array({run("esfa", 3000, 0, shows), run("none", 3000, 0, shows),
                                    run("none", 1000, 0, shows)}));
  CHECK(r[0].found);
  CHECK_FALSE(r[0].agrees);
  CHECK(r[0].measured == "esfa, none");
  // Unstable there, it does not count; below 3 N/mm nothing counts.
  r = check(rows, json::array({run("esfa", 3000, 0, shows), spring_unstable, run("none", 1000, 0, shows)}));
  CHECK(r[0].agrees);
  CHECK(r[0].measured == "esfa");
  // Nobody displays it: the claim that SFA does fails.
  CHECK_FALSE(check(rows, json::array({run("esfa", 3000, 0, soft)}))[0].agrees);
  CHECK_FALSE(check(rows, json::array({run("esfa", 1000, 0, shows)}))[0].found);
}

TEST_CASE("claims: the table fits 160 columns, counts only the claims that were run and says what its columns mean",
          "[claims]") {
  json rows = json::array();
  for (int i = 0; i < 3; ++i)
    rows.push_back({{"definition", "unstable"}, {"stabilizer", "none"}, {"stiffness", 5000.0},
                    {"paper", "unstable (Fig. 5c-d), with a long note on what the paper shows"}});
  rows.push_back({{"definition", "stable"}, {"stabilizer", "not_in_this_bench"}, {"stiffness", 5000.0}});
  json bouncing = run("none", 5000, 0, {{"stability_reason", std::string(300, 'x')}});
  bouncing["stable"] = false;
  bouncing["instability"] = "bouncing";
  const std::string table = claims_table(check(rows, json::array({bouncing})));
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) CHECK(display_width(line) <= 160);
  CHECK_THAT(table, Catch::Contains("3 of 3 claims agree (1 more not run"));
  CHECK_THAT(table, Catch::Contains("agrees: the scene's own hand"));
  CHECK_THAT(table, Catch::Contains("holds for: the share of the cell's hands and seeds"));
  CHECK_THAT(table, Catch::Contains("unstable: bouncing"));
}

TEST_CASE("claims: the own hand is the smallest whatever order the runs come in, and a row's error is thrown in row order",
          "[claims][stream]") {
  // §IX: the own hand (sample 0) comes last; before it a drawn hand sees the plain spring display 3 N/mm.
  const json family = json::array({{{"definition", "only_sfa_displays"}, {"family", {"sfa", "esfa"}},
                                    {"at_least", "3 N/mm"}}});
  const json shows = {{"first_touch_rate_hardness", 3000.0}, {"displayed_stiffness", 3000.0}};
  const json runs = json::array({run("none", 3000, 2, shows), run("esfa", 3000, 2, shows), run("esfa", 3000, 1, shows),
                                 run("esfa", 3000, 0, shows)});
  json reversed = json::array();
  for (auto it = runs.rbegin(); it != runs.rend(); ++it) reversed.push_back(*it);
  for (const json& order : {runs, reversed}) {
    const auto r = check(family, order);
    CHECK(r[0].agrees);
    CHECK(r[0].measured == "esfa");
    CHECK(r[0].runs == 3);   // hands
    CHECK(r[0].holds == 2);  // all but sample 2
  }
  // A cell's own hand: sample 0 at its smallest seed, however late it comes.
  const json near = json::array({{{"definition", "first_touch_rate_hardness"}, {"stabilizer", "esfa"},
                                  {"stiffness", 5000.0}, {"near", "5 N/mm"}}});
  json late = run("esfa", 5000, 0, {{"first_touch_rate_hardness", 5000.0}});
  late["seed"] = 1;
  json early = run("esfa", 5000, 0, {{"first_touch_rate_hardness", 900.0}});
  early["seed"] = 2;
  const auto r = check(near, json::array({run("esfa", 5000, 3, {{"first_touch_rate_hardness", 700.0}}), early, late}));
  CHECK(r[0].agrees);
  CHECK(r[0].measured == "5e+03");
  CHECK(r[0].holds == 1);
  // Row 0 cannot be read only once its cell has a value; row 1 never. Row 0's error is the one thrown.
  const json rows = json::array({{{"definition", "first_touch_rate_hardness"}, {"stabilizer", "esfa"}, {"stiffness", 5000.0}},
                                 {{"definition", "no_such_claim"}}});
  CHECK_THROWS_WITH(check(rows, json::array({run("esfa", 5000, 0, {{"first_touch_rate_hardness", 5000.0}})})),
                    Catch::Contains("_claims.0.near: required"));
  CHECK_THROWS_WITH(check(rows, json::array()), Catch::Contains("_claims.1.definition: unknown claim definition"));
}
