#pragma once
// A plain-text table for terminal reports: a header row (units in the
// header), right-aligned numbers, left-aligned text.
#include <string>
#include <vector>

namespace haptic::bench {

class Table {
 public:
  explicit Table(std::vector<std::string> header);
  void add_row(std::vector<std::string> cells);
  std::string render() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// "1.23" with `digits` after the point; "-" for NaN.
std::string fixed(double value, int digits);

}  // namespace haptic::bench
