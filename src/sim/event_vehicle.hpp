#pragma once
// What an event does to the vehicle, applied to the state before the phase it starts is flown:
// the mass changes of its transition (MassEvent: Eqs. V-1 to V-5), then the instantaneous
// velocity addition (Eqs. VI-15 to VI-17, dynamics/impulse.hpp) with the new phase's attitude.

#include <span>
#include <vector>

#include "openpost/dynamics/flight_model.hpp"
#include "openpost/sim/flight.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::sim {

struct MassChange {
  double jettisoned_N = 0.0;  // W- - W+ (negative when a new stage is heavier): WJETTM
};

// Changes x (mass and propellant consumed) for `mass` at event `event`, `before` every variable
// just before it and `history` the events so far (messages in `units`). Throws DiagnosticError for a jettison heavier
// than the vehicle or a mass-fraction table outside (0, 1].
[[nodiscard]] MassChange apply_event_mass(const MassEvent& mass, const EventSettings& event, const VariableValues& before,
                                          std::span<const EventOccurrence> history, UnitSystem units,
                                          std::vector<double>& x);

// The impulse of `event`, applied to x at time t with the phase's `model`; {0, 0} when it has
// none. Throws DiagnosticError when its propellant is not less than the vehicle's weight.
struct ImpulseChange {
  double delta_v_m_s = 0.0;
  double propellant_N = 0.0;
};
[[nodiscard]] ImpulseChange apply_event_impulse(const EventSettings& event, const dynamics::FlightModel& model, double t,
                                                UnitSystem units, std::vector<double>& x);

}  // namespace openpost::sim
