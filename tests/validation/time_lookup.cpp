#include "time_lookup.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace openpost::validation {

std::optional<std::size_t> exact_row(std::span<const double> time, double t) {
  const auto first = std::lower_bound(time.begin(), time.end(), t - kExactStamp_s);
  if (first == time.end() || *first > t + kExactStamp_s) return std::nullopt;
  return static_cast<std::size_t>(std::distance(time.begin(), first));
}

std::optional<Sample> value_at(std::span<const double> time, std::span<const double> values, double t) {
  if (const std::optional<std::size_t> row = exact_row(time, t)) return Sample{values[*row], false};
  if (time.empty() || t < time.front() || t > time.back()) return std::nullopt;
  // No stamp within kExactStamp_s: time[hi - 1] < t < time[hi].
  const auto hi = static_cast<std::size_t>(std::distance(time.begin(), std::lower_bound(time.begin(), time.end(), t)));
  const std::size_t lo = hi - 1;
  const double fraction = (t - time[lo]) / (time[hi] - time[lo]);
  return Sample{values[lo] + fraction * (values[hi] - values[lo]), true};
}

std::vector<double> undo_float_stamps(std::span<const double> time) {
  std::vector<double> grid(time.begin(), time.end());
  if (time.size() < 2) return grid;
  const double step = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  for (std::size_t k = 0; k < time.size(); ++k) {
    grid[k] = time.front() + static_cast<double>(k) * step;
    if (static_cast<double>(static_cast<float>(grid[k])) != time[k]) return {time.begin(), time.end()};
  }
  return grid;
}

std::optional<std::size_t> first_unordered_time(std::span<const double> time) {
  for (std::size_t i = 0; i < time.size(); ++i)
    if (std::isnan(time[i]) || (i > 0 && time[i] < time[i - 1])) return i;
  return std::nullopt;
}

}  // namespace openpost::validation
