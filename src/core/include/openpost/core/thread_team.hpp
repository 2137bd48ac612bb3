#pragma once
// How many threads a parallel loop over `work` items starts: `requested` (0: one per core), never
// more than the items (a thread without an item only spins, costing CPU, and a search's few
// perturbed trajectories or a short Monte Carlo run would otherwise wake every core), at least one.

#include <algorithm>
#include <cstddef>
#include <thread>

namespace openpost {

[[nodiscard]] inline int thread_team(std::size_t requested, std::size_t work) {
  const std::size_t cores = std::max<std::size_t>(1, std::thread::hardware_concurrency());
  const std::size_t wanted = requested > 0 ? requested : cores;
  return static_cast<int>(std::clamp<std::size_t>(std::min(wanted, work), 1, 1024));
}

}  // namespace openpost
