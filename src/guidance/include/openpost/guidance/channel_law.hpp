#pragma once
// The law that commands one steering angle (manual "Angular steering", Eqs. V-62 to V-65): a
// cubic polynomial, a table, a piecewise-linear function reaching a value at a later event, or
// linear error / error-rate feedback. Laws are plain values in SI (angles in radians), resolved
// once when a phase starts; evaluation reads the dictionary variables by id and allocates
// nothing (STYLE.md P2, P4).

#include <array>
#include <optional>
#include <variant>
#include <vector>

#include "openpost/core/variable_values.hpp"
#include "openpost/core/variables.hpp"
#include "openpost/math/variable_table.hpp"

namespace openpost::guidance {

// Eq. V-62: theta(y) = c0 + c1 y + c2 y^2 + c3 y^3, y a dictionary variable; c_i in rad per
// (SI unit of y)^i. A constant angle is the polynomial with c1 = c2 = c3 = 0.
struct PolynomialLaw {
  VariableId argument = variable_id("TDURP");
  std::array<double, 4> coefficients{};

  [[nodiscard]] double at(double y) const {
    return coefficients[0] + y * (coefficients[1] + y * (coefficients[2] + y * coefficients[3]));
  }
};

// Eq. V-63: theta = table(arguments) x MULT (the table's constant, times the multiplier
// variable's value when it names one).
struct TableLaw {
  math::VariableTable table;
};

// Eq. V-64: theta(y) = c1 + (c2 - c1) / (y2 - y1) (y - y1): from the angle c1 when the phase
// starts, where the designated event's criterion y is y1, to c2 when y reaches the event's
// value y2.
struct PiecewiseLinearLaw {
  VariableId argument{};         // the designated event's criterion
  double start_argument = 0.0;   // y1
  double start_angle_rad = 0.0;  // c1
  double end_argument = 1.0;     // y2 (never equal to y1)
  double end_angle_rad = 0.0;    // c2
};

// Eq. V-65: theta = c1 + K_D (F_a - F_d) + K_R (Fdot_a - Fdot_d), the classic path-control law:
// F_a is a dictionary variable (the steering function), Fdot_a the variable that is its rate (0
// when none is named), F_d and Fdot_d their desired values.
struct FeedbackLaw {
  double nominal_rad = 0.0;  // c1
  VariableId function{};
  std::optional<VariableId> function_rate;
  double desired = 0.0;
  double desired_rate = 0.0;
  double displacement_gain = 0.0;  // K_D, rad per SI unit of F
  double rate_gain = 0.0;          // K_R, rad per SI unit of F per second
};

using ChannelLaw = std::variant<PolynomialLaw, TableLaw, PiecewiseLinearLaw, FeedbackLaw>;

// The angle the law commands at `values` (rad). A table whose OUTSIDE is ERROR throws
// DiagnosticError out of range.
[[nodiscard]] double commanded_angle(const ChannelLaw& law, const VariableValues& values);

// The dictionary variables the law reads (its argument, table arguments and multiplier, or
// feedback function and rate), for the phase set-up's checks.
[[nodiscard]] std::vector<VariableId> variables_read(const ChannelLaw& law);

// A table law's clamped look-ups (deck OUTSIDE = 'CLAMP') added to `counts` by table NAME; the
// other laws have no table and add nothing.
void add_clamp_counts(const ChannelLaw& law, math::TableClampCounts& counts);

}  // namespace openpost::guidance
