#include "openpost/math/clamp_counter.hpp"

#include <algorithm>

namespace openpost::math {

void add_clamp_count(TableClampCounts& counts, std::string_view name, std::uint64_t count) {
  if (count == 0) return;
  const auto it = std::find_if(counts.begin(), counts.end(), [&](const TableClampCount& c) { return c.table == name; });
  if (it != counts.end())
    it->count += count;
  else
    counts.push_back({std::string(name), count});
}

}  // namespace openpost::math
