#include "haptic/bench/report/progress_bar.hpp"

#include <unistd.h>

#include <cstdio>

namespace haptic::bench {

ProgressBar::ProgressBar(std::size_t total, std::string label, bool enabled)
    : total_(total), label_(std::move(label)), enabled_(enabled && isatty(STDERR_FILENO)) {
  if (enabled_) draw();
}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::advance() {
  std::lock_guard lock(mutex_);
  ++done_;
  if (enabled_) draw();
}

void ProgressBar::finish() {
  std::lock_guard lock(mutex_);
  if (enabled_ && !finished_) std::fputs("\n", stderr);
  finished_ = true;
}

void ProgressBar::draw() {
  constexpr int kWidth = 30;
  const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu  %.1f s", label_.c_str(), filled,
               "##############################", kWidth - filled, "", done_, total_, elapsed);
  std::fflush(stderr);
}

}  // namespace haptic::bench
