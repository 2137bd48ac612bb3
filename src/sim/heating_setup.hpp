#pragma once
// The aeroheating model of a phase, from the heating inputs in force (HEATOP, RNOSE, RHOHT, VCHT,
// HEATT, HFACT, HRATIO, PANWA, PANA): docs/heating.md.

#include <optional>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck.hpp"
#include "openpost/vehicle/heating.hpp"

namespace openpost::sim {

[[nodiscard]] std::optional<vehicle::HeatingModel> heating(const input::Deck& deck, const input::InputSet& inputs,
                                                           Diagnostics& out);

}  // namespace openpost::sim
