// Generalized acceleration steering's solution (Eq. V-66) on systems with closed-form roots, and
// its three failures.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "openpost/core/diagnostic.hpp"
#include "openpost/guidance/acceleration_steering.hpp"

namespace openpost::guidance {
namespace {

constexpr VariableId kY1 = variable_id("AZB");
constexpr VariableId kY2 = variable_id("ASM");

// y1 = 3 sin(u0), y2 = u1^3 + u0: nonlinear and coupled; for the targets 1.5 and pi/6 + 8 the
// root is u = (pi/6, 2).
struct Coupled final : ControlledForces {
  void evaluate(const Controls& u, VariableValues& values) const override {
    values[kY1] = 3.0 * std::sin(u[0]);
    values[kY2] = u[1] * u[1] * u[1] + u[0];
  }
};

// y1 = the gain times u0: linear (gain 0 has no authority).
struct Linear final : ControlledForces {
  double gain = 1.0;
  void evaluate(const Controls& u, VariableValues& values) const override { values[kY1] = gain * u[0]; }
};

AccelerationSteering two_equations(double tolerance) {
  AccelerationSteering s;
  s.count = 2;
  s.controls[0] = {.kind = ControlKind::channel, .channel = 0, .variable = variable_id("ALPHA"), .lower = -1.0, .upper = 1.0};
  s.controls[1] = {.kind = ControlKind::throttle, .channel = 0, .variable = variable_id("ETA"), .lower = 0.0, .upper = 5.0};
  s.equations[0] = {.variable = kY1, .target = 1.5, .tolerance = tolerance};
  s.equations[1] = {.variable = kY2, .target = std::numbers::pi / 6.0 + 8.0, .tolerance = tolerance};
  return s;
}

AccelerationSteering one_equation(double target, double upper) {
  AccelerationSteering s;
  s.count = 1;
  s.controls[0] = {.kind = ControlKind::channel, .channel = 0, .variable = variable_id("ALPHA"), .lower = -upper, .upper = upper};
  s.equations[0] = {.variable = kY1, .target = target, .tolerance = 1e-10};
  return s;
}

TEST(AccelerationSteering, NewtonFindsTheCoupledRoot) {
  const Coupled system;
  VariableValues values;
  const AccelerationSolution s = solve_acceleration_steering(two_equations(1e-12), {0.2, 1.0, 0.0}, system, values);
  // Residuals within 1e-12; the root's sensitivity (inverse Jacobian) is O(1), so the controls
  // agree with the closed form to a few 1e-12.
  EXPECT_NEAR(s.controls[0], std::numbers::pi / 6.0, 1e-11);
  EXPECT_NEAR(s.controls[1], 2.0, 1e-11);
  EXPECT_LE(std::abs(s.residuals[0]), 1e-12);
  EXPECT_LE(std::abs(s.residuals[1]), 1e-12);
  // `values` holds the solution's evaluation, not a perturbed one.
  EXPECT_DOUBLE_EQ(values[kY1], 3.0 * std::sin(s.controls[0]));
  EXPECT_GT(s.iterations, 2u);
  EXPECT_LT(s.iterations, 10u);  // Newton from (0.2, 1): quadratic once close
}

TEST(AccelerationSteering, NominalControlsThatMeetTheEquationsAreKept) {
  const Linear system;
  VariableValues values;
  const AccelerationSolution s = solve_acceleration_steering(one_equation(0.25, 1.0), {0.25, 0.0, 0.0}, system, values);
  EXPECT_EQ(s.iterations, 0u);
  EXPECT_EQ(s.controls[0], 0.25);
}

TEST(AccelerationSteering, ALinearEquationIsSolvedInOneStepToTheDifferenceError) {
  // Forward differences of a linear function are exact to rounding: one step, then met.
  Linear system;
  system.gain = 4.0;
  VariableValues values;
  const AccelerationSolution s = solve_acceleration_steering(one_equation(2.0, 1.0), {0.0, 0.0, 0.0}, system, values);
  EXPECT_EQ(s.iterations, 1u);
  EXPECT_NEAR(s.controls[0], 0.5, 1e-10);
}

std::string failure(const AccelerationSteering& steering, const ControlledForces& system) {
  VariableValues values;
  try {
    (void)solve_acceleration_steering(steering, {0.0, 1.0, 0.0}, system, values);
  } catch (const DiagnosticError& e) {
    return e.diagnostic().id + ": " + e.diagnostic().message;
  }
  return "no failure";
}

TEST(AccelerationSteering, AnEquationTheControlsDoNotMoveHasNoAuthority) {
  Linear system;
  system.gain = 0.0;
  const std::string message = failure(one_equation(2.0, 1.0), system);
  EXPECT_NE(message.find("GUIDANCE_STEERING_NO_AUTHORITY"), std::string::npos) << message;
  // The equation, its value, target and residual (AZB in m/s^2), and the control (ALPHA in deg).
  EXPECT_NE(message.find("AZB = 0 m/s^2 (target 2 m/s^2, residual -2 m/s^2); controls ALPHA = 0 deg"),
            std::string::npos)
      << message;
}

TEST(AccelerationSteering, ABoundThatStopsTheIterationIsReported) {
  // y = u0 = 2 needs u0 = 2 rad, beyond the bound 1 rad: the control is held at 1 rad (57.3 deg).
  const Linear system;
  const std::string message = failure(one_equation(2.0, 1.0), system);
  EXPECT_NE(message.find("GUIDANCE_STEERING_LIMIT_REACHED"), std::string::npos) << message;
  EXPECT_NE(message.find("residual -1 m/s^2"), std::string::npos) << message;
  EXPECT_NE(message.find("ALPHA = 57.2957795 deg"), std::string::npos) << message;
  EXPECT_NE(message.find("ALPHA is held at its bound: the upper bound GAMAX(1) = 57.2957795 deg"), std::string::npos)
      << message;
}

std::string message_id(const AccelerationSteering& steering, const ControlledForces& system) {
  VariableValues values;
  try {
    (void)solve_acceleration_steering(steering, {0.2, 1.0, 0.0}, system, values);
  } catch (const DiagnosticError& e) {
    return e.diagnostic().id;
  }
  return "no failure";
}

TEST(AccelerationSteering, AnAngleBoundThatStopsOneOfTwoControlsIsNamed) {
  // The coupled root is u = (pi/6, 2) = (30 deg, 2); GAMAX(1) = 0.4 rad (22.9183118 deg, hand:
  // 0.4 * 180/pi) keeps ALPHA below it. The other control keeps moving to make up for it (Newton
  // pushes ALPHA out each step), so until issue 18 this ran out of iterations and said
  // GUIDANCE_STEERING_NOT_CONVERGED "in 20 iterations"; the bound is what stops it.
  AccelerationSteering steering = two_equations(1e-12);
  steering.controls[0].upper = 0.4;
  const Coupled system;
  EXPECT_EQ(message_id(steering, system), "GUIDANCE_STEERING_LIMIT_REACHED");
  VariableValues values;
  try {
    (void)solve_acceleration_steering(steering, {0.2, 1.0, 0.0}, system, values);
    ADD_FAILURE() << "no failure";
  } catch (const DiagnosticError& e) {
    const std::string& message = e.diagnostic().message;
    EXPECT_NE(message.find("ALPHA is held at its bound: the upper bound GAMAX(1) = 22.9183118 deg"), std::string::npos)
        << message;
    EXPECT_EQ(message.find("ETA is held"), std::string::npos) << message;
    EXPECT_NE(message.find("controls ALPHA = 22.9183118 deg, ETA = "), std::string::npos) << message;
    EXPECT_EQ(message.find("GAITER"), std::string::npos) << message;
  }
}

TEST(AccelerationSteering, ABoundIsNamedWhenTheIterationLimitComesFirst) {
  // As above, with GAITER = 3: ALPHA is held at GAMAX(1) = 0.4 rad from the first step (AZB =
  // 3 sin(ALPHA) cannot reach 1.5 m/s^2 below 0.5236 rad), while ETA is still moving to make up
  // for it when the limit comes. Before issue 18 this said GUIDANCE_STEERING_NOT_CONVERGED "in 3
  // iterations (GAITER)", as a flight's 20 iterations did where the finite differences keep the
  // free control moving by a few ulps; the bound is what stops the solution.
  AccelerationSteering steering = two_equations(1e-12);
  steering.controls[0].upper = 0.4;
  steering.max_iterations = 3;
  const std::string message = failure(steering, Coupled{});
  EXPECT_NE(message.find("GUIDANCE_STEERING_LIMIT_REACHED"), std::string::npos) << message;
  EXPECT_NE(message.find("ALPHA is held at its bound: the upper bound GAMAX(1) = 22.9183118 deg (after 3 iterations)"),
            std::string::npos)
      << message;
}

TEST(AccelerationSteering, AThrottleBoundThatStopsTheSolutionIsNamed) {
  // The root needs ETA = 2; GAMAX(2) = 1.5 holds it (ETA is dimensionless: no unit).
  AccelerationSteering steering = two_equations(1e-12);
  steering.controls[1].upper = 1.5;
  const std::string message = failure(steering, Coupled{});
  EXPECT_NE(message.find("GUIDANCE_STEERING_LIMIT_REACHED"), std::string::npos) << message;
  EXPECT_NE(message.find("ETA is held at its bound: the upper bound GAMAX(2) = 1.5"), std::string::npos) << message;
  // A lower bound: the target y1 = -1.5 needs ALPHA = -30 deg, below GAMIN(1) = -1e-1 rad
  // (-5.72957795 deg).
  steering = two_equations(1e-12);
  steering.controls[0].lower = -0.1;
  steering.equations[0].target = -1.5;
  const std::string lower = failure(steering, Coupled{});
  EXPECT_NE(lower.find("GUIDANCE_STEERING_LIMIT_REACHED"), std::string::npos) << lower;
  EXPECT_NE(lower.find("ALPHA is held at its bound: the lower bound GAMIN(1) = -5.72957795 deg"), std::string::npos)
      << lower;
}

TEST(AccelerationSteering, TheIterationLimitIsReported) {
  AccelerationSteering steering = two_equations(1e-12);
  steering.max_iterations = 1;
  const std::string message = failure(steering, Coupled{});
  EXPECT_NE(message.find("GUIDANCE_STEERING_NOT_CONVERGED"), std::string::npos) << message;
  EXPECT_NE(message.find("in 1 iterations (GAITER)"), std::string::npos) << message;
}

}  // namespace
}  // namespace openpost::guidance
