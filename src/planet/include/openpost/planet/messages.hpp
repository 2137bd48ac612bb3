#pragma once
// The planet domain's message catalog (STYLE.md P10). Identifiers are stable: tests and users rely
// on them. Each format's arguments are listed beside it. Values are printed in SI; the deck layer
// adds the key path and the user's unit.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::planet::messages {

// {0} constant (manual symbol, e.g. "RE"), {1} value
inline constexpr MessageSpec planet_value_not_finite{
    "PLANET_VALUE_NOT_FINITE", Severity::error, "planet constant {0} = {1} is not a finite number"};

// {0} constant ("RE", "RP" or "MU"), {1} value, {2} its SI unit
inline constexpr MessageSpec planet_value_not_positive{
    "PLANET_VALUE_NOT_POSITIVE", Severity::error, "planet constant {0} = {1} {2} is not positive"};

// {0} polar radius (m), {1} equatorial radius (m)
inline constexpr MessageSpec planet_polar_radius_exceeds_equatorial{
    "PLANET_POLAR_RADIUS_EXCEEDS_EQUATORIAL", Severity::error,
    "polar radius RP = {0} m exceeds the equatorial radius RE = {1} m (prolate planets are not "
    "modelled)"};

// {0} requested degree, {1} lowest degree, {2} highest degree
inline constexpr MessageSpec gravity_degree_unsupported{
    "GRAVITY_DEGREE_UNSUPPORTED", Severity::error,
    "zonal gravity of degree {0} is not available; degrees {1} to {2} are"};

inline constexpr std::array all_messages{
    planet_value_not_finite,
    planet_value_not_positive,
    planet_polar_radius_exceeds_equatorial,
    gravity_degree_unsupported,
};

}  // namespace openpost::planet::messages
