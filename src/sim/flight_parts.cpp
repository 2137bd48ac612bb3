#include "flight_parts.hpp"

#include <algorithm>
#include <cstdint>

#include "openpost/dynamics/clamp_counts.hpp"

namespace openpost::sim::detail {

void add_flown_clamp_counts(const dynamics::FlightModel& model, const math::TableClampCounts& atmosphere_at_start,
                            math::TableClampCounts& flown) {
  math::TableClampCounts phase;
  dynamics::add_clamp_counts(model, phase);
  for (const math::TableClampCount& c : phase) {
    std::uint64_t before = 0;
    for (const math::TableClampCount& b : atmosphere_at_start)
      if (b.table == c.table) before = b.count;
    math::add_clamp_count(flown, c.table, c.count - std::min(before, c.count));
  }
}

}  // namespace openpost::sim::detail
