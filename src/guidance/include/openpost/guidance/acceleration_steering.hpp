#pragma once
// Generalized acceleration steering (manual "Generalized Acceleration Steering", Eqs. V-66 to
// V-68): at each derivative evaluation, the steering variables u (up to three: steering angles
// of the phase's angle set and the throttle) are the solution of the user's equations
//   e(u) = y(u) - y_d = 0                                                         (Eq. V-66)
// on dictionary variables y computed from the forces (AZB, ASM, ...). The solution is Newton's
// iteration with forward-difference partials, each a re-evaluation of the force part of the
// derivative at trial controls (ControlledForces); a step is clipped to the controls' bounds.
// It starts from the controls' nominal values (their channel laws, or the throttle's ETA), so the
// derivative stays a pure function of (t, x).
//
//   AccelerationSolution s = solve_acceleration_steering(steering, nominal, forces, values);

#include <array>
#include <cstddef>
#include <limits>
#include <span>

#include "openpost/core/variable_values.hpp"
#include "openpost/core/variables.hpp"

namespace openpost::guidance {

inline constexpr std::size_t kMaxSteeringEquations = 3;

// What a control moves: a channel of the phase's angle set (0..2, its order in steering.hpp), or
// the throttle.
enum class ControlKind { channel, throttle };

struct SteeringControl {
  ControlKind kind = ControlKind::channel;
  std::size_t channel = 0;  // for ControlKind::channel
  VariableId variable{};    // the output it is (ALPHA, PITI, ETA, ...), for messages
  double lower = -std::numeric_limits<double>::infinity();  // SI
  double upper = std::numeric_limits<double>::infinity();
};

// y - y_d = 0, met when |y - y_d| <= tolerance (SI).
struct SteeringEquation {
  VariableId variable{};
  double target = 0.0;
  double tolerance = 0.0;
};

// As many controls as equations (the system is square), at most three of each.
struct AccelerationSteering {
  std::size_t count = 0;
  std::array<SteeringControl, kMaxSteeringEquations> controls{};
  std::array<SteeringEquation, kMaxSteeringEquations> equations{};
  std::size_t max_iterations = 20;
};

using Controls = std::array<double, kMaxSteeringEquations>;  // the first `count` are used

// The force part of the derivative at trial controls: writes every variable it computes
// (the dependent variables among them) to `values`.
class ControlledForces {
 public:
  virtual ~ControlledForces() = default;
  virtual void evaluate(const Controls& controls, VariableValues& values) const = 0;
};

struct AccelerationSolution {
  Controls controls{};
  Controls residuals{};  // y - y_d at the solution
  std::size_t iterations = 0;
};

// Solves Eq. V-66 from `nominal` (clipped to the bounds). On return `values` holds the force
// part's variables at the solution. Throws DiagnosticError: GUIDANCE_STEERING_NOT_CONVERGED (the
// iteration limit), GUIDANCE_STEERING_NO_AUTHORITY (the partials are singular: an equation does
// not depend on the controls), GUIDANCE_STEERING_LIMIT_REACHED (a bound stops the iteration), each
// naming the equations, residuals and controls.
[[nodiscard]] AccelerationSolution solve_acceleration_steering(const AccelerationSteering& steering,
                                                               const Controls& nominal, const ControlledForces& forces,
                                                               VariableValues& values);

}  // namespace openpost::guidance
