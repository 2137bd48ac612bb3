#pragma once
// The message catalog of the steering computed in the derivative (STYLE.md P10): generalized
// acceleration steering's solution and the rate options' kinematics, thrown from the derivative;
// the flight adds the phase and the time (SIM_STEP_FAILED). Identifiers are stable.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::guidance::messages {

// {0} the equations and residuals ("AZB - (-9.80665) = 0.12 m/s^2"), {1} the controls, {2} iterations
inline constexpr MessageSpec steering_not_converged{
    "GUIDANCE_STEERING_NOT_CONVERGED", Severity::error,
    "generalized acceleration steering did not meet its equations in {2} iterations (GAITER): {0}; "
    "controls {1}"};

// {0} the equations and residuals, {1} the controls
inline constexpr MessageSpec steering_no_authority{
    "GUIDANCE_STEERING_NO_AUTHORITY", Severity::error,
    "generalized acceleration steering cannot meet its equations: their partials with respect to the "
    "controls are singular (an equation does not depend on them, e.g. no thrust for the throttle or "
    "no dynamic pressure for the angles): {0}; controls {1}"};

// {0} the equations and residuals, {1} the controls, {2} each control that a bound stops, with the
// bound ("ALPHA is held at its bound: the upper bound GAMAX(1) = 10 deg"), {3} iterations
inline constexpr MessageSpec steering_limit_reached{
    "GUIDANCE_STEERING_LIMIT_REACHED", Severity::error,
    "generalized acceleration steering cannot meet its equations within the controls' bounds "
    "(GAMIN, GAMAX): {0}; controls {1}; {2} (after {3} iterations)"};

// {0} the rate option (RATOPT)
inline constexpr MessageSpec rate_option_singular{
    "GUIDANCE_RATE_OPTION_SINGULAR", Severity::error,
    "rate steering option {0} (RATOPT) cannot give the body rates at this attitude: the rates it takes "
    "do not fix the others (a singularity of its equations, Eqs. V-48 to V-53; e.g. options 5 and 7 "
    "divide by the body x component of the velocity direction)"};

inline constexpr std::array all_steering_solution_messages{
    steering_not_converged, steering_no_authority, steering_limit_reached, rate_option_singular,
};

}  // namespace openpost::guidance::messages
