#pragma once
// A tally of clamped look-ups (STYLE.md P9: each clamp event is counted and reported at the end of
// a run), kept by the tables (table.hpp) and the atmospheres' altitude range. `const` evaluation
// bumps it from several threads at once; copies take the current count, so a copied model carries
// its history; relaxed order suffices for a pure tally. Only the clamped path pays for it: one
// relaxed atomic increment, no allocation, no string.

#include <atomic>
#include <cstdint>

namespace openpost::math {

class ClampCounter {
 public:
  ClampCounter() = default;
  ClampCounter(const ClampCounter& other) : count_(other.value()) {}
  ClampCounter& operator=(const ClampCounter& other) {
    count_.store(other.value(), std::memory_order_relaxed);
    return *this;
  }
  ~ClampCounter() = default;

  void increment() const { count_.fetch_add(1, std::memory_order_relaxed); }
  [[nodiscard]] std::uint64_t value() const { return count_.load(std::memory_order_relaxed); }

 private:
  mutable std::atomic<std::uint64_t> count_{0};
};

}  // namespace openpost::math
