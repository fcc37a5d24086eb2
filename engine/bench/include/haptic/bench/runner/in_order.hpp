#pragma once
// Hands items finished by any thread to one consumer in index order (0, 1,
// ...): an item that finishes early waits until those before it have been
// handed over, so that what the consumer sees, and writes, does not depend
// on the number of threads. Only the items that finished out of order are
// held: those finished while an earlier one was still running (with runs
// of like cost, a few per thread), never all of them.
#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <utility>

namespace haptic::bench {

template <class T>
class InOrder {
 public:
  explicit InOrder(std::function<void(T&&)> consumer) : consumer_(std::move(consumer)) {}

  // Thread-safe; the consumer runs under the lock, one item at a time.
  void deliver(std::size_t index, T&& item) {
    std::lock_guard lock(mutex_);
    if (index != next_) {
      waiting_.emplace(index, std::move(item));
      return;
    }
    consumer_(std::move(item));
    ++next_;
    for (auto it = waiting_.begin(); it != waiting_.end() && it->first == next_; it = waiting_.erase(it)) {
      consumer_(std::move(it->second));
      ++next_;
    }
  }

  // Items handed over so far, and items waiting for an earlier one.
  std::size_t delivered() const {
    std::lock_guard lock(mutex_);
    return next_;
  }
  std::size_t waiting() const {
    std::lock_guard lock(mutex_);
    return waiting_.size();
  }

 private:
  std::function<void(T&&)> consumer_;
  mutable std::mutex mutex_;
  std::map<std::size_t, T> waiting_;
  std::size_t next_ = 0;
};

}  // namespace haptic::bench
