#pragma once
// A tally of clamped look-ups (STYLE.md P9: each clamp event is counted and reported at the end of
// a run), kept by the tables (table.hpp) and the atmospheres' altitude range. `const` evaluation
// bumps it from several threads at once; copies take the current count, so a copied model carries
// its history; relaxed order suffices for a pure tally. Only the clamped path pays for it: one
// relaxed atomic increment, no allocation, no string.

#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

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

// The look-ups one table clamped (deck OUTSIDE = 'CLAMP'), for the report at the end of a run
// (STYLE.md P9).
struct TableClampCount {
  std::string table;  // NAME
  std::uint64_t count = 0;
};
using TableClampCounts = std::vector<TableClampCount>;

// Adds `count` look-ups of the table `name` to `counts`: to its entry if it has one (a table
// built for several phases or models has one entry, the sum of its builds' counts), else as a new
// entry at the end; a count of 0 adds nothing. A copy of a table starts from its original's count
// (ClampCounter), so collect from the models that were flown, not from a model and its copy both.
// Not for the integration loop: the caller collects the counts once, at the end of a run.
void add_clamp_count(TableClampCounts& counts, std::string_view name, std::uint64_t count);

}  // namespace openpost::math
