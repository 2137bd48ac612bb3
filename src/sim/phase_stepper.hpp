#pragma once
// The integrator of a phase (INTEG, ENCKEM, RELTOL, ABSTOL; docs/integrators.md section 7): one
// alternative per method, built for the phase's state when the phase starts.

#include <cstddef>
#include <optional>
#include <variant>

#include "openpost/integrators/adams.hpp"
#include "openpost/integrators/encke.hpp"
#include "openpost/integrators/laplace.hpp"
#include "openpost/integrators/rk4.hpp"
#include "openpost/integrators/shanks8.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::sim {

using Stepper = std::variant<integrators::Rk4, integrators::Shanks8, integrators::Adams, integrators::Laplace,
                             integrators::Encke<integrators::Rk4Method>, integrators::Encke<integrators::Shanks8Method>>;

// The stepper `setup` asks for, for a state of `dimension` components, into `stepper`.
void emplace_stepper(std::optional<Stepper>& stepper, const PhaseSettings& setup, std::size_t dimension);

}  // namespace openpost::sim
