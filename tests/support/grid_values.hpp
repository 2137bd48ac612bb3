#pragma once
// Test support: a table's values F from a closed-form function at every grid point, first
// argument varying fastest (deck F order), so that the expected value of every interpolation of
// multilinear data is known exactly.

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace openpost::test {

template <std::size_t N>
std::vector<double> grid_values(const std::vector<std::vector<double>>& breakpoints,
                                const std::function<double(const std::array<double, N>&)>& f) {
  std::size_t count = 1;
  for (const auto& axis : breakpoints) count *= axis.size();
  std::vector<double> values;
  values.reserve(count);
  for (std::size_t flat = 0; flat < count; ++flat) {
    std::array<double, N> point{};
    std::size_t rest = flat;
    for (std::size_t axis = 0; axis < N; ++axis) {
      point[axis] = breakpoints[axis][rest % breakpoints[axis].size()];
      rest /= breakpoints[axis].size();
    }
    values.push_back(f(point));
  }
  return values;
}

}  // namespace openpost::test
