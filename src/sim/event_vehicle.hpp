#pragma once
// What an event does to the vehicle, applied to the state before the phase it starts is flown:
// the mass changes (manual Eqs. V-1 to V-5), then the instantaneous velocity addition (Eqs. VI-15
// to VI-17, dynamics/impulse.hpp) with the new phase's attitude. The mass changes:
//   - a group that sets WGTSG or WPLD starts a new stage: W+ = W_stg + W_pld          (Eq. V-1)
//   - otherwise W+ = W- - W_jett - W_PR                                             (Eq. V-2)
//     with W_jett = WJETT, or W_P (1/lambda - 1) from the mass-fraction table MFRACT  (Eq. V-5)
//     (W_P the propellant loaded before the event), and W_PR the propellant remaining now or at
//     the earlier event JETPEV (JETPRP);
//   - the propellant consumed W_PC starts at WPC0 if given, at 0 where WPROPI loads a stage, and
//     is carried across the event otherwise; propellant jettisoned counts as gone from the tank.

#include <span>
#include <vector>

#include "openpost/dynamics/flight_model.hpp"
#include "openpost/input/deck.hpp"
#include "openpost/sim/flight.hpp"

namespace openpost::sim {

struct MassChange {
  double jettisoned_N = 0.0;  // W- - W+ (negative when a new stage is heavier): WJETTM
};

// Changes x (mass and propellant consumed) for the event whose group is `group` (its own inputs),
// `inputs` the phase's inputs after the carry-over rule, `previous` those of the phase it ends,
// `before` every variable just before the event and `history` the events so far. Throws
// DiagnosticError for a jettison heavier than the vehicle or a mass-fraction table outside (0, 1].
[[nodiscard]] MassChange apply_event_mass(const input::Deck& deck, const input::Phase& group,
                                          const input::InputSet& inputs, const input::InputSet& previous,
                                          const VariableValues& before, std::span<const EventOccurrence> history,
                                          std::vector<double>& x);

// The impulse the group `group` asks for (DELV or WPDELV, ISPDV, DVINCP, DVINCY), applied to x at
// time t with the phase's `model`; {0, 0} when it asks for none. Throws DiagnosticError when its
// propellant is not less than the vehicle's weight.
struct ImpulseChange {
  double delta_v_m_s = 0.0;
  double propellant_N = 0.0;
};
[[nodiscard]] ImpulseChange apply_event_impulse(const input::Phase& group, const dynamics::FlightModel& model, double t,
                                                std::vector<double>& x);

}  // namespace openpost::sim
