#pragma once
// A plain-text table for terminal reports: a header row (units in the
// header), right-aligned numbers, left-aligned text. Widths count
// characters, not bytes (UTF-8: "§", "µ").
#include <string>
#include <vector>

namespace haptic::bench {

class Table {
 public:
  explicit Table(std::vector<std::string> header);
  void add_row(std::vector<std::string> cells);
  // Column `c` is text whatever it holds (no right-aligned numbers).
  void left_align(std::size_t c);
  std::string render() const;

 private:
  std::vector<std::string> header_;
  std::vector<bool> left_;
  std::vector<std::vector<std::string>> rows_;
};

// Characters of a UTF-8 string as a terminal shows them.
std::size_t display_width(const std::string& s);
// At most `n` characters: a longer string is cut and ends in "...".
std::string cut_to_width(const std::string& s, std::size_t n);

// "1.23" with `digits` after the point; "-" for NaN.
std::string fixed(double value, int digits);

}  // namespace haptic::bench
