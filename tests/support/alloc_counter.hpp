#pragma once
// Counts calls to the global operator new, to prove that a servo path does
// not allocate: take a count, run the ticks, compare.
#include <cstddef>

namespace haptic::test {

std::size_t allocation_count() noexcept;

// Counts allocations made while the object lives.
class AllocationScope {
 public:
  AllocationScope() : start_(allocation_count()) {}
  std::size_t allocations() const noexcept { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace haptic::test
