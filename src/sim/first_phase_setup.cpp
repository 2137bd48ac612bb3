#include "first_phase_setup.hpp"

#include "openpost/dynamics/state_layout.hpp"
#include "openpost/sim/first_phase.hpp"
#include "openpost/sim/messages.hpp"
#include "steering_start.hpp"

namespace openpost::sim {

using messages::number_text;

std::optional<Diagnostic> check_start(const FlightSettings& flight) {
  if (flight.phases.empty() || flight.events.empty())
    return make_diagnostic(messages::initial_state, "the flight's settings have no phase or no event");
  const dynamics::FlightModel& model = flight.phases.front().model;
  const std::vector<double>& x = flight.initial_state;
  if (x.size() != dynamics::state_size(model.integrands.size(), model.auxiliary.target_vehicle))
    return make_diagnostic(messages::initial_state, "the initial state's size does not fit the first phase's models");
  if (!(x[dynamics::kMassIndex] > 0.0) && (model.aerodynamics.form != vehicle::AeroForm::none || model.propulsion.thrusting()))
    return make_diagnostic(messages::initial_state,
                           "the vehicle has aerodynamics or engines but no mass: give WGTSG (its weight) in event 1");
  return std::nullopt;
}

std::variant<StartedPhase, Diagnostic> start_first_phase(const FlightSettings& flight) {
  if (std::optional<Diagnostic> problem = check_start(flight)) return std::move(*problem);
  StartedPhase started{.setup = flight.phases.front(), .state = flight.initial_state};
  dynamics::FlightModel& model = started.setup.model;
  model.phase_start_time_s = 0.0;
  model.auxiliary.range.initial_position_E_m = dynamics::position_I(started.state);  // E and I coincide at t = 0
  model.C_LI = launch_frame(flight.launch_frame, model.spheroid, model.auxiliary.range.initial_position_E_m);
  const double event = flight.events.front().spec.number;
  try {
    if (const std::optional<Diagnostic> problem = start_steering(started.setup.steering_start, model, event, nullptr,
                                                                 0.0, started.state))
      return make_diagnostic(messages::phase_not_built, number_text(event), 0.0, problem->message);
  } catch (const DiagnosticError& e) {
    return make_diagnostic(messages::phase_not_built, number_text(event), 0.0, e.diagnostic().message);
  }
  return started;
}

std::optional<FirstPhase> first_phase(const FlightSettings& flight, Diagnostic* failure) {
  std::variant<StartedPhase, Diagnostic> started = start_first_phase(flight);
  if (Diagnostic* d = std::get_if<Diagnostic>(&started)) {
    if (failure) *failure = std::move(*d);
    return std::nullopt;
  }
  StartedPhase& phase = std::get<StartedPhase>(started);
  return FirstPhase{.model = std::move(phase.setup.model), .state = std::move(phase.state)};
}

}  // namespace openpost::sim
