// A report written with its runs spooled is byte for byte the report's
// dump(2) with the runs in memory: nested objects and arrays, empty ones,
// escaped strings, no runs at all.
#include <catch2/catch.hpp>

#include <sstream>

#include "haptic/bench/report/run_spool.hpp"

using namespace haptic::bench;
using nlohmann::json;

namespace {

json record(int i) {
  return {{"run_index", i},
          {"stability_reason", "line one\nline \"two\"\t\u00e9"},
          {"objects", json::array({{{"object", "wall"}, {"pressing_paths", json::array({1.5, i})}}, json::object()})},
          {"flags", json::array()},
          {"null_reasons", json::object()},
          {"operator", i % 2 ? json() : json{{"grasp", "firm"}, {"sample", i}}},
          {"peak_force", 0.1 * i}};
}

std::string spooled(const json& head, const json& runs) {
  RunSpool spool;
  for (const auto& r : runs) spool.add(r);
  CHECK(spool.size() == runs.size());
  std::ostringstream out;
  spool.write(out, head);
  return out.str();
}

}  // namespace

TEST_CASE("run spool: the written report equals dump(2) of the report held in memory", "[bench][stream]") {
  const json head = {{"bench", {{"matrix", json::array({{{"scene", "a.json"}, {"seeds", 1}}})}, {"runs_total", 3}}},
                     {"cells", json::array({{{"iqr", {nullptr, nullptr}}, {"median", nullptr}}})},
                     {"units", {{"peak_force", "N"}}},
                     {"runs", json::array()}};
  for (int count : {0, 1, 3}) {
    INFO(count << " runs");
    json runs = json::array();
    for (int i = 0; i < count; ++i) runs.push_back(record(i));
    json whole = head;
    whole["runs"] = runs;
    CHECK(spooled(head, runs) == whole.dump(2));
  }
  // Keys after "runs" (sorted) and an empty head.
  json later = {{"runs", json::array()}, {"zeta", {1, 2}}};
  json whole = later;
  whole["runs"] = json::array({record(5)});
  CHECK(spooled(later, whole["runs"]) == whole.dump(2));
  CHECK(spooled(json::object(), json::array()) == json::object().dump(2));
}
