#pragma once
// A per-tick log held in memory that is reserved before the run, so pushing a
// row in the servo tick never allocates. Written to CSV after the run.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <boost/config.hpp>

namespace haptic {

class BOOST_SYMBOL_VISIBLE Recorder {
 public:
  Recorder(std::vector<std::string> columns, std::size_t max_rows);

  // Drops the row (and counts it) once max_rows are held.
  void push(std::span<const double> row) noexcept;

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  std::size_t dropped() const { return dropped_; }
  double at(std::size_t row, std::size_t column) const { return data_[row * columns_.size() + column]; }
  // Index of a column; throws Error listing the columns when absent.
  std::size_t column(const std::string& name) const;
  std::vector<double> series(const std::string& name) const;

  void write_csv(const std::filesystem::path& file) const;
  void clear() noexcept { rows_ = 0; dropped_ = 0; }

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
  std::size_t max_rows_;
  std::size_t rows_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace haptic
