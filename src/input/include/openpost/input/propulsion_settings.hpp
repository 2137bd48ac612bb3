#pragma once
// A phase's engines and throttle from its deck inputs (STYLE.md P2): ENGMOD, ENGON, TVAC, TVACT,
// ISPV, WDOTT, AE, TJT, WDJT, ENGIP, ENGIY, the trim geometry XENG YENG ZENG and ENGTRM, ETA,
// ETAT and the scale factors THRSCL, ISPSCL (docs/propulsion.md), as the vehicle domain's own
// settings. An engine exists once any of its thrust or flow data is given. The deck reader checks
// them (check_propulsion) with the same vehicle::make_propulsion the phase set-up builds the model
// with.

#include "openpost/input/deck.hpp"
#include "openpost/vehicle/propulsion.hpp"

namespace openpost::input {

// The settings of the phase whose inputs (after the carry-over rule) are `inputs`.
[[nodiscard]] vehicle::PropulsionSettings propulsion_settings(const Deck& deck, const InputSet& inputs);

}  // namespace openpost::input
