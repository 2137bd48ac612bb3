#pragma once
// What each event does to the vehicle, from its group (manual Eqs. V-1 to V-5, VI-15 to VI-17;
// sim/flight_settings.hpp): the mass changes of an event occurring over a phase in force, and its
// impulse. Problems (an undefined or invalid mass-fraction table) are deck errors, found here.

#include <optional>

#include "openpost/core/diagnostic.hpp"
#include "openpost/dynamics/impulse.hpp"
#include "openpost/input/deck.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::scenario {

// The mass changes of the event whose group is `group`, `inputs` the phase's inputs after the
// carry-over rule and `previous` those of the phase it ends. Problems go to `out`.
[[nodiscard]] sim::MassEvent mass_event(const input::Deck& deck, const input::Phase& group, const input::InputSet& inputs,
                                        const input::InputSet& previous, Diagnostics& out);

// The impulse the group asks for (DELV or WPDELV, ISPDV, DVINCP, DVINCY); none when it asks for none.
[[nodiscard]] std::optional<dynamics::ImpulseSpec> event_impulse(const input::Phase& group);

}  // namespace openpost::scenario
