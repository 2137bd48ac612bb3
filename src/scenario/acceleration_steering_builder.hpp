#pragma once
// Generalized acceleration steering of a phase from its inputs (GASTR, GACTL, GAVAR, GAVAL,
// GATOL, GAITER, GAMIN, GAMAX; docs/steering.md): the controls, equations, tolerances and bounds
// in SI, checked against the phase's steering and engines.

#include <array>
#include <optional>

#include "openpost/core/diagnostic.hpp"
#include "openpost/dynamics/flight_model.hpp"
#include "openpost/input/deck.hpp"

namespace openpost::scenario {

// Sets model.acceleration_steering (count 0 unless GASTR). `channel_variables` are the outputs of
// the phase's angle set in channel order (ALPHA BETA BNKANG, ...), none under rate steering. Every
// problem is appended to `out`; returns whether there was none.
[[nodiscard]] bool build_acceleration_steering(const input::Deck& deck, const input::Phase& phase,
                                               const std::optional<std::array<VariableId, 3>>& channel_variables,
                                               dynamics::FlightModel& model, Diagnostics& out);

}  // namespace openpost::scenario
