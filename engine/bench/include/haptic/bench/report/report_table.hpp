#pragma once
// The side-by-side terminal table of a bench (report_table() in report.hpp),
// folded one run at a time: one table per scene, a row per stiffness and
// stabilizer in order of first appearance. Per row it keeps counts, the
// first 12 failing operator samples, the errors, and per run only the ten
// doubles whose exact medians need every value (80 bytes a run), not the
// run's record.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haptic::bench {

class ReportTable {
 public:
  void add(const nlohmann::json& run);
  std::string render() const;

  // The medians' columns, in the table's order: the record's key and the
  // scale to the table's unit.
  struct Column {
    const char* key;
    double scale;
    int digits;
  };

 private:
  struct Row {
    std::string stabilizer;
    bool from_scene = false;
    double desired_stiffness = 0;  // N/m, of the row's first run
    int seed = 0;                  // of the row's first run (the failing list names other seeds)
    std::string first_instability;
    bool first_limited = false;
    std::size_t runs = 0;
    int ok = 0, n = 0;
    std::vector<std::string> errors;
    std::vector<std::string> failing;  // the first 12
    std::vector<std::vector<double>> values;  // per Column, per run
    std::vector<double> settle;               // per run with a verdict; inf: never settled
  };
  struct Scene {
    std::string name;
    std::vector<Row> rows;
    std::map<std::string, std::size_t> index;
  };
  std::vector<Scene> scenes_;
};

}  // namespace haptic::bench
