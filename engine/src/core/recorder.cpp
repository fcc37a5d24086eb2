#include "haptic/recorder.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "haptic/errors.hpp"

namespace haptic {

Recorder::Recorder(std::vector<std::string> columns, std::size_t max_rows)
    : columns_(std::move(columns)), max_rows_(max_rows) {
  data_.resize(columns_.size() * max_rows_);  // reserved up front: push() never allocates
}

void Recorder::push(std::span<const double> row) noexcept {
  if (rows_ >= max_rows_) {
    ++dropped_;
    return;
  }
  const std::size_t n = std::min(row.size(), columns_.size());
  std::copy_n(row.begin(), n, data_.begin() + static_cast<std::ptrdiff_t>(rows_ * columns_.size()));
  ++rows_;
}

std::size_t Recorder::column(const std::string& name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  if (it == columns_.end()) {
    std::string list;
    for (const auto& c : columns_) list += (list.empty() ? "" : ", ") + c;
    throw Error("recorder: no column \"" + name + "\" (columns: " + list + ")");
  }
  return static_cast<std::size_t>(it - columns_.begin());
}

std::vector<double> Recorder::series(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> out(rows_);
  for (std::size_t r = 0; r < rows_; ++r) out[r] = at(r, c);
  return out;
}

void Recorder::write_csv(const std::filesystem::path& file) const {
  std::ofstream out(file);
  if (!out) throw Error(file.string() + ": cannot write the log");
  for (std::size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << columns_[c];
  out << '\n';
  char buffer[32];
  for (std::size_t r = 0; r < rows_; ++r) {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      // %.17g round-trips doubles exactly, so logs compare bit for bit.
      std::snprintf(buffer, sizeof buffer, "%.17g", at(r, c));
      out << (c ? "," : "") << buffer;
    }
    out << '\n';
  }
  if (!out) throw Error(file.string() + ": write failed");
}

}  // namespace haptic
