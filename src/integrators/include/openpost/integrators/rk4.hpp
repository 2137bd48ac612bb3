#pragma once
// The classical 4th-order Runge-Kutta method (Kutta 1901), manual Table VI-1, p. VI-13:
//   0   |
//   1/2 | 1/2
//   1/2 | 0    1/2
//   1   | 0    0    1
//       | 1/6  1/3  1/3  1/6

#include <string_view>

#include "openpost/integrators/butcher_tableau.hpp"
#include "openpost/integrators/explicit_runge_kutta.hpp"
#include "openpost/integrators/stepper.hpp"

namespace openpost::integrators {

struct Rk4Method {
  static constexpr std::string_view name = "RK4";
  static constexpr int order = 4;
  static constexpr ButcherTableau<4> tableau{
      {Fraction{0, 1}, Fraction{1, 2}, Fraction{1, 2}, Fraction{1, 1}},
      {row_over<4>(1, {}),
       row_over<4>(2, {1}),
       row_over<4>(2, {0, 1}),
       row_over<4>(1, {0, 0, 1})},
      row_over<4>(6, {1, 2, 2, 1}),
  };
};

using Rk4 = ExplicitRungeKutta<Rk4Method>;
static_assert(FixedStepper<Rk4>);

}  // namespace openpost::integrators
