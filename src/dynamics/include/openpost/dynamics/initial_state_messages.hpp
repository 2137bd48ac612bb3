#pragma once
// The messages of the initial-state conversions (STYLE.md P10). Identifiers are stable: tests and
// users rely on them. Each format's arguments are listed beside it; inputs are named by their
// POST variable (GDLAT, VELR, ...). Lengths and speeds are printed in SI, angles in degrees.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::dynamics::messages {

// {0} variable, {1} value
inline constexpr MessageSpec initial_value_not_finite{
    "INITIAL_VALUE_NOT_FINITE", Severity::error, "initial condition {0} = {1} is not a finite number"};

// {0} variable (GDLAT, GCLAT or GAMMAI/R/A), {1} value (deg)
inline constexpr MessageSpec initial_angle_out_of_range{
    "INITIAL_ANGLE_OUT_OF_RANGE", Severity::error,
    "initial condition {0} = {1:.12g} deg is outside [-90, 90] deg"};

// {0} variable (VELI, VELR or VELA), {1} value (m/s)
inline constexpr MessageSpec initial_speed_negative{
    "INITIAL_SPEED_NEGATIVE", Severity::error, "initial speed {0} = {1} m/s is negative"};

// {0} latitude variable, {1} latitude (deg), {2} height variable (ALTITO or GCRAD), {3} height
// (m), {4} the limit (m) it must exceed
inline constexpr MessageSpec initial_height_unreachable{
    "INITIAL_HEIGHT_UNREACHABLE", Severity::error,
    "no point at {0} = {1:.12g} deg has {2} = {3} m: it must exceed {4} m at that latitude"};

inline constexpr std::array initial_state_messages{
    initial_value_not_finite,
    initial_angle_out_of_range,
    initial_speed_negative,
    initial_height_unreachable,
};

}  // namespace openpost::dynamics::messages
