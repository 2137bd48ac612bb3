#pragma once
// The messages of the equations of motion themselves (STYLE.md P10): physical impossibilities met
// while a phase is flown. The flight loop adds the phase and the time. Identifiers are stable.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::dynamics::messages {

// {0} mass (kg), {1} thrust (N)
inline constexpr MessageSpec mass_exhausted{
    "MASS_EXHAUSTED", Severity::error,
    "the engines burn ({1} N) a vehicle of mass {0} kg: its propellant and structure are used up; end the burn "
    "with an event (e.g. CRITR = 'WPROP', VALUE = 0.0) that turns the engines off (ENGON)"};

inline constexpr std::array all_messages{mass_exhausted};

}  // namespace openpost::dynamics::messages
