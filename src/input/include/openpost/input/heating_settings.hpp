#pragma once
// A phase's aeroheating settings from its deck inputs (STYLE.md P2): HEATOP, RNOSE, RHOHT, VCHT,
// the tables HEATT and HFACT, and the panel inputs HRATIO, PANWA, PANA (docs/heating.md), as the
// vehicle domain's own settings. The deck reader checks them (check_heating) with the same
// vehicle::make_heating the phase set-up builds the model with.

#include "openpost/input/deck.hpp"
#include "openpost/vehicle/heating.hpp"

namespace openpost::input {

// The settings of the phase whose inputs (after the carry-over rule) are `inputs`; table names
// are looked up in `deck` (a name not found was reported when the deck was read).
[[nodiscard]] vehicle::HeatingSettings heating_settings(const Deck& deck, const InputSet& inputs);

}  // namespace openpost::input
