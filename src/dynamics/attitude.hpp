#pragma once
// The "attitude" stage of the equations of motion (docs/steering.md): the body axes the phase's
// steering puts the vehicle in, and every attitude output.

#include <span>

#include "openpost/core/linear_algebra.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/dynamics/flight_model.hpp"

namespace openpost::dynamics {

// C_BI, inertial to body, from the phase's steering at `values` (which hold everything computed
// before the attitude: time, position, velocities, air data, mass) and, under rate steering, the
// quaternion of the state x, whose rate it writes to dxdt (Eq. V-40). Writes ALPHA BETA BNKANG
// ALPTOT, the inertial and relative Euler angles and the body rates. C_GI is [IG] at the
// position, v_air_G the atmosphere-relative velocity in the geographic frame.
[[nodiscard]] Mat3 evaluate_attitude(const FlightModel& model, std::span<const double> x, const Mat3& C_GI,
                                     const Vec3& v_air_G, VariableValues& values, std::span<double> dxdt);

// [GA], Eq. III-8, from the velocity itself: x_A along v_G, y_A horizontal to its right, the
// same matrix as make_C_AG(Az, gamma) without trigonometry. A vertical velocity takes Az = 0, a
// zero velocity the local horizontal North (the conventions of the azimuth and flight-path
// outputs, auxiliary.cpp).
[[nodiscard]] Mat3 velocity_frame_C_AG(const Vec3& v_G);

}  // namespace openpost::dynamics
