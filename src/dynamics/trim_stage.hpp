#pragma once
// The "static trim" stage of the equations of motion (docs/trim.md, Eqs. VI-18 to VI-26): after
// the attitude and the air data, before the aerodynamic forces and the propulsion. It balances the
// pitch and yaw moments about the c.g. by the trimming engines' gimbal angles, which the
// propulsion stage then uses, or by the flap deflections DELFP, DELFY, which the aerodynamic
// tables then read.

#include <optional>

#include "openpost/core/variable_values.hpp"
#include "openpost/dynamics/flight_model.hpp"
#include "openpost/vehicle/propulsion.hpp"

namespace openpost::dynamics {

// Writes XCG YCG ZCG, CM CLN, AMYB AMZB, TTMYB TTMZB, TMYB TMZB, TRIMIP TRIMIY, DELFP DELFY (all 0
// without trim) and returns the trimming engines' angles. Reads DYNP ALPHA PRES TEMP and the
// tables' arguments from `values`; the engines at `throttle` if given, else at ETA or ETAT.
// Throws DiagnosticError when the trim fails.
[[nodiscard]] vehicle::GimbalTrim evaluate_trim(const FlightModel& model, VariableValues& values,
                                                std::optional<double> throttle = std::nullopt);

}  // namespace openpost::dynamics
