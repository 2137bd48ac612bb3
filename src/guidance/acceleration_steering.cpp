#include "openpost/guidance/acceleration_steering.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/units.hpp"
#include "openpost/guidance/acceleration_steering_messages.hpp"

namespace openpost::guidance {
namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxSteeringEquations, kMaxSteeringEquations>;
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSteeringEquations, 1>;

// The forward-difference step of a control: 1e-7 of its size, at least 1e-7 (rad, or throttle);
// the partials' relative error is then about 1e-7, which slows Newton's convergence only slightly.
constexpr double kRelativeStep = 1e-7;

// A value in the metric deck unit of its variable (deg for angles), for the messages.
std::string value_text(VariableId variable, double si) {
  const Dimension dimension = variable_info(variable).dimension;
  const std::string_view unit = deck_unit(dimension, UnitSystem::metric).symbol;
  const double value = from_si(si, dimension, UnitSystem::metric);
  return unit.empty() ? fmt::format("{:.9g}", value) : fmt::format("{:.9g} {}", value, unit);
}

std::string equations_text(const AccelerationSteering& s, const VariableValues& values) {
  std::string text;
  for (std::size_t i = 0; i < s.count; ++i) {
    const SteeringEquation& e = s.equations[i];
    text += fmt::format("{}{} = {} (target {}, residual {})", i ? "; " : "", variable_info(e.variable).name,
                        value_text(e.variable, values[e.variable]), value_text(e.variable, e.target),
                        value_text(e.variable, values[e.variable] - e.target));
  }
  return text;
}

std::string controls_text(const AccelerationSteering& s, const Controls& u) {
  std::string text;
  for (std::size_t j = 0; j < s.count; ++j)
    text += fmt::format("{}{} = {}", j ? ", " : "", variable_info(s.controls[j].variable).name,
                        value_text(s.controls[j].variable, u[j]));
  return text;
}

// Which bound, if any, the last Newton step of each control was clipped to: -1 lower, +1 upper.
using HeldSides = std::array<int, kMaxSteeringEquations>;

// "ALPHA is held at its bound: the upper bound GAMAX(1) = 10 deg" for each held control, "; "
// between them. The bounds are GAMIN(j)/GAMAX(j) (the throttle's default range is 0 to 1).
std::string held_text(const AccelerationSteering& s, const HeldSides& held) {
  std::string text;
  for (std::size_t j = 0; j < s.count; ++j) {
    if (held[j] == 0) continue;
    const SteeringControl& c = s.controls[j];
    const bool upper = held[j] > 0;
    text += fmt::format("{}{} is held at its bound: the {} bound {}({}) = {}", text.empty() ? "" : "; ",
                        variable_info(c.variable).name, upper ? "upper" : "lower", upper ? "GAMAX" : "GAMIN", j + 1,
                        value_text(c.variable, upper ? c.upper : c.lower));
  }
  return text;
}

bool any_held(const HeldSides& held) {
  return std::any_of(held.begin(), held.end(), [](int side) { return side != 0; });
}

Vector residuals(const AccelerationSteering& s, const VariableValues& values) {
  Vector e(static_cast<Eigen::Index>(s.count));
  for (std::size_t i = 0; i < s.count; ++i)
    e[static_cast<Eigen::Index>(i)] = values[s.equations[i].variable] - s.equations[i].target;
  return e;
}

bool met(const AccelerationSteering& s, const Vector& e) {
  for (std::size_t i = 0; i < s.count; ++i)
    if (!(std::abs(e[static_cast<Eigen::Index>(i)]) <= s.equations[i].tolerance)) return false;
  return true;
}

double clipped(const SteeringControl& c, double u) { return std::clamp(u, c.lower, c.upper); }

// d e / d u by forward differences (backward at an upper bound), each column one re-evaluation of
// the force part from a copy of `values`.
Matrix partials(const AccelerationSteering& s, const Controls& u, const Vector& e, const ControlledForces& forces,
                const VariableValues& values) {
  const auto n = static_cast<Eigen::Index>(s.count);
  Matrix J(n, n);
  for (std::size_t j = 0; j < s.count; ++j) {
    double h = kRelativeStep * std::max(1.0, std::abs(u[j]));
    if (u[j] + h > s.controls[j].upper) h = -h;
    Controls trial = u;
    trial[j] += h;
    VariableValues perturbed = values;
    forces.evaluate(trial, perturbed);
    J.col(static_cast<Eigen::Index>(j)) = (residuals(s, perturbed) - e) / h;
  }
  return J;
}

}  // namespace

AccelerationSolution solve_acceleration_steering(const AccelerationSteering& steering, const Controls& nominal,
                                                 const ControlledForces& forces, VariableValues& values) {
  AccelerationSolution solution;
  for (std::size_t j = 0; j < steering.count; ++j) solution.controls[j] = clipped(steering.controls[j], nominal[j]);
  HeldSides held{};
  const auto limit_reached = [&](std::size_t iterations) {
    return DiagnosticError(make_diagnostic(messages::steering_limit_reached, equations_text(steering, values),
                                           controls_text(steering, solution.controls), held_text(steering, held),
                                           iterations));
  };
  for (std::size_t iteration = 0;; ++iteration) {
    forces.evaluate(solution.controls, values);
    const Vector e = residuals(steering, values);
    for (std::size_t i = 0; i < steering.count; ++i) solution.residuals[i] = e[static_cast<Eigen::Index>(i)];
    solution.iterations = iteration;
    if (met(steering, e)) return solution;
    if (iteration == steering.max_iterations) {
      // A control the last step pushed against its bound is what stops the solution: the others
      // keep moving to make up for it until the iteration limit.
      if (any_held(held)) throw limit_reached(iteration);
      throw DiagnosticError(make_diagnostic(messages::steering_not_converged, equations_text(steering, values),
                                            controls_text(steering, solution.controls), iteration));
    }
    const Eigen::FullPivLU<Matrix> lu(partials(steering, solution.controls, e, forces, values));
    if (!lu.isInvertible())
      throw DiagnosticError(make_diagnostic(messages::steering_no_authority, equations_text(steering, values),
                                            controls_text(steering, solution.controls)));
    const Vector step = lu.solve(-e);
    bool moved = false;
    for (std::size_t j = 0; j < steering.count; ++j) {
      const SteeringControl& c = steering.controls[j];
      const double wanted = solution.controls[j] + step[static_cast<Eigen::Index>(j)];
      const double next = clipped(c, wanted);
      held[j] = wanted > c.upper ? 1 : (wanted < c.lower ? -1 : 0);
      moved = moved || next != solution.controls[j];
      solution.controls[j] = next;
    }
    if (!moved && any_held(held)) throw limit_reached(iteration + 1);
  }
}

}  // namespace openpost::guidance
