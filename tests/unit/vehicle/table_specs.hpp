#pragma once
// Table specs for the vehicle tests, filled from closed-form functions so that the expected value
// of every interpolation is known exactly (linear interpolation reproduces multilinear data).

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "grid_values.hpp"
#include "openpost/math/table_spec.hpp"

namespace openpost::vehicle::test_support {

// A table of `arguments` (dictionary names) with values f at every grid point, first argument
// varying fastest (deck F order).
template <std::size_t N>
math::TableSpec spec_from(std::string name, std::vector<std::string> arguments,
                          std::vector<std::vector<double>> breakpoints,
                          const std::function<double(const std::array<double, N>&)>& f) {
  math::TableSpec spec;
  spec.name = std::move(name);
  spec.argument_names = std::move(arguments);
  spec.breakpoints = std::move(breakpoints);
  spec.values = openpost::test::grid_values<N>(spec.breakpoints, f);
  return spec;
}

// A table of one argument that is `value` everywhere (one breakpoint: constant for any argument).
inline math::TableSpec constant_spec(std::string name, std::string argument, double value) {
  math::TableSpec spec;
  spec.name = std::move(name);
  spec.argument_names = {std::move(argument)};
  spec.breakpoints = {{0.0}};
  spec.values = {value};
  return spec;
}

}  // namespace openpost::vehicle::test_support
