#pragma once
// The orbit domain's message catalog (STYLE.md P10). Identifiers are stable: tests and users rely
// on them. Each format's arguments are listed beside it; `all_messages` is for docs/messages.md.
// Values are printed in SI (m, m/s, rad, m^3/s^2); the deck layer adds the key path and the
// user's unit.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::orbit::messages {

// {0} mu
inline constexpr MessageSpec mu_not_positive{
    "ORBIT_MU_NOT_POSITIVE", Severity::error,
    "the gravitational parameter mu = {0} m^3/s^2 is not a positive finite number"};

// {0} "position" or "velocity", {1} its components
inline constexpr MessageSpec state_not_finite{
    "ORBIT_STATE_NOT_FINITE", Severity::error,
    "the inertial {0} ({1}) is not finite: it defines no conic"};

inline constexpr MessageSpec position_zero{
    "ORBIT_POSITION_ZERO", Severity::error,
    "the inertial position is at the planet's centre: it defines no conic"};

// {0} element (the OrbitSpec field), {1} value
inline constexpr MessageSpec element_not_finite{"ORBIT_ELEMENT_NOT_FINITE", Severity::error,
                                                "orbital element {0} = {1} is not a finite number"};

// {0} perigee radius (m)
inline constexpr MessageSpec perigee_radius_not_positive{
    "ORBIT_PERIGEE_RADIUS_NOT_POSITIVE", Severity::error,
    "the perigee radius {0} m is not positive"};

// {0} apogee radius (m), {1} perigee radius (m)
inline constexpr MessageSpec apogee_below_perigee{
    "ORBIT_APOGEE_BELOW_PERIGEE", Severity::error,
    "the apogee radius {0} m is below the perigee radius {1} m (an orbit given by its apsides is "
    "an ellipse or a circle; a hyperbolic orbit cannot be given by apogee)"};

// {0} inclination (rad)
inline constexpr MessageSpec inclination_out_of_range{
    "ORBIT_INCLINATION_OUT_OF_RANGE", Severity::error,
    "the inclination {0} rad is outside [0, pi] (give a retrograde orbit by i > pi/2)"};

inline constexpr std::array all_messages{
    mu_not_positive,
    state_not_finite,
    position_zero,
    element_not_finite,
    perigee_radius_not_positive,
    apogee_below_perigee,
    inclination_out_of_range,
};

}  // namespace openpost::orbit::messages
