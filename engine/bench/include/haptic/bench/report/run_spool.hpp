#pragma once
// A bench report written with its runs streamed: each finished run's record
// goes, as text, to a temporary file (in run order), and the report is
// written at the end around it. The file is byte for byte what
// `report.dump(2)` of the whole report (report.hpp) gives, without the runs
// in memory (a record is ~20 KB as JSON values, ~4 KB as text).
#include <cstddef>
#include <cstdio>
#include <memory>
#include <ostream>

#include <nlohmann/json.hpp>

namespace haptic::bench {

class RunSpool {
 public:
  RunSpool();  // throws Error when no temporary file can be made
  void add(const nlohmann::json& run);
  std::size_t size() const { return runs_; }
  // `head` with its "runs" (an empty array, report_head()) filled from the
  // spool: as head.dump(2) with every added run in "runs". Throws Error on a
  // write error.
  void write(std::ostream& out, const nlohmann::json& head) const;

 private:
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Close> file_;
  std::size_t runs_ = 0;
};

}  // namespace haptic::bench
