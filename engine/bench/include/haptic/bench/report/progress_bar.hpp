#pragma once
// A progress bar on stderr, drawn only when stderr is a terminal.
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace haptic::bench {

class ProgressBar {
 public:
  // enabled = false (or stderr not a tty) draws nothing.
  ProgressBar(std::size_t total, std::string label, bool enabled = true);
  ~ProgressBar();
  void advance();  // thread-safe
  void finish();

 private:
  void draw();
  std::size_t total_, done_ = 0;
  std::string label_;
  bool enabled_;
  bool finished_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace haptic::bench
