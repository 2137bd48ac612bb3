#pragma once
// The propulsion model of a phase, from the engine inputs in force (ENGMOD, ENGON, TVAC, TVACT,
// ISPV, WDOTT, AE, TJT, WDJT, ENGIP, ENGIY, ETA, ETAT). An engine exists once its thrust data
// are given; it burns in the phases where it is on.

#include <optional>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck.hpp"
#include "openpost/vehicle/propulsion.hpp"

namespace openpost::sim {

[[nodiscard]] std::optional<vehicle::PropulsionModel> propulsion(const input::Deck& deck, const input::InputSet& inputs,
                                                                 Diagnostics& out);

}  // namespace openpost::sim
