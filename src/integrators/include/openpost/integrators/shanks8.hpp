#pragma once
// Shanks' 8th-order, 12-stage Runge-Kutta formula "8-12": E. B. Shanks, "Solutions of
// Differential Equations by Evaluations of Functions", Math. Comp. 20 (1966) 21-38; also NASA
// TN D-2920 (1965). It is POST's 8th-order method, manual Table VI-2, p. VI-13 (printed there
// rounded to 4 decimals). The exact fractions are those of the reference tableau
// (../shared/reference/numerical_data.md section 1 and shanks_rk8_12_coefficients.csv, checked
// there against all 200 order conditions in exact arithmetic); each row is written over Shanks'
// common denominator. There is no embedded error estimate: a fixed-step method.

#include <string_view>

#include "openpost/integrators/butcher_tableau.hpp"
#include "openpost/integrators/explicit_runge_kutta.hpp"
#include "openpost/integrators/stepper.hpp"

namespace openpost::integrators {

struct Shanks8Method {
  static constexpr std::string_view name = "RK8 (Shanks 8-12)";
  static constexpr int order = 8;
  static constexpr ButcherTableau<12> tableau{
      {Fraction{0, 1}, Fraction{1, 9}, Fraction{1, 6}, Fraction{1, 4}, Fraction{1, 10},
       Fraction{1, 6}, Fraction{1, 2}, Fraction{2, 3}, Fraction{1, 3}, Fraction{5, 6},
       Fraction{5, 6}, Fraction{1, 1}},
      {row_over<12>(1, {}),
       row_over<12>(9, {1}),
       row_over<12>(24, {1, 3}),
       row_over<12>(16, {1, 0, 3}),
       row_over<12>(500, {29, 0, 33, -12}),
       row_over<12>(972, {33, 0, 0, 4, 125}),
       row_over<12>(36, {-21, 0, 0, 76, 125, -162}),
       row_over<12>(243, {-30, 0, 0, -32, 125, 0, 99}),
       row_over<12>(324, {1175, 0, 0, -3456, -6250, 8424, 242, -27}),
       row_over<12>(324, {293, 0, 0, -852, -1375, 1836, -118, 162, 324}),
       row_over<12>(1620, {1303, 0, 0, -4260, -6875, 9990, 1030, 0, 0, 162}),
       row_over<12>(4428, {-8595, 0, 0, 30720, 48750, -66096, 378, -729, -1944, -1296, 3240})},
      row_over<12>(840, {41, 0, 0, 0, 0, 216, 272, 27, 27, 36, 180, 41}),
  };
};

using Shanks8 = ExplicitRungeKutta<Shanks8Method>;
static_assert(FixedStepper<Shanks8>);

}  // namespace openpost::integrators
