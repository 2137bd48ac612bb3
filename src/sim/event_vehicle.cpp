#include "event_vehicle.hpp"

#include <fmt/format.h>

#include "openpost/core/constants.hpp"
#include "openpost/dynamics/impulse.hpp"
#include "openpost/dynamics/state_layout.hpp"
#include "openpost/sim/messages.hpp"

namespace openpost::sim {
namespace {

using messages::number_text;

[[noreturn]] void impossible(const EventSettings& event, double t, std::string what) {
  Diagnostic d = make_diagnostic(messages::mass_change_invalid, number_text(event.spec.number), number_text(t), what);
  d.loc = event.spec.loc;
  throw DiagnosticError(std::move(d));
}

// W_jett of Eq. V-2: WJETT, or from the mass-fraction table (Eq. V-5) at the event.
double jettison_weight(const MassEvent& mass, const EventSettings& event, const VariableValues& before) {
  if (!mass.mass_fraction) return mass.jettison_N;
  const double lambda = mass.mass_fraction->evaluate(before);
  if (!(lambda > 0.0 && lambda <= 1.0))
    impossible(event, before[variable_id("TIME")],
               fmt::format("the mass fraction from table '{}' is {}; it must be in (0, 1]", mass.mass_fraction_table, lambda));
  return mass.propellant_loaded_before_N * (1.0 / lambda - 1.0);
}

// W_PR of Eq. V-2: the propellant remaining now, or at an earlier event (JETPRP, JETPEV).
double propellant_jettisoned(const MassEvent& mass, const EventSettings& event, const VariableValues& before,
                             std::span<const EventOccurrence> history) {
  switch (mass.propellant_jettison) {
    case PropellantJettison::none: return 0.0;
    case PropellantJettison::now: return before[variable_id("WPROP")];
    case PropellantJettison::at_event: break;
  }
  for (auto it = history.rbegin(); it != history.rend(); ++it)
    if (it->number == mass.propellant_event) return it->values[variable_id("WPROP")];
  impossible(event, before[variable_id("TIME")],
             fmt::format("JETPEV = {} names an event that has not occurred", number_text(mass.propellant_event)));
}

}  // namespace

MassChange apply_event_mass(const MassEvent& mass, const EventSettings& event, const VariableValues& before,
                            std::span<const EventOccurrence> history, UnitSystem units, std::vector<double>& x) {
  const double weight_before_N = x[dynamics::kMassIndex] * kStandardGravity_m_s2;
  double weight_after_N = weight_before_N;
  double propellant_gone_N = 0.0;
  if (mass.new_stage_weight_N) {
    weight_after_N = *mass.new_stage_weight_N;  // Eq. V-1
  } else {
    propellant_gone_N = propellant_jettisoned(mass, event, before, history);
    weight_after_N = weight_before_N - jettison_weight(mass, event, before) - propellant_gone_N;  // Eq. V-2
  }
  if (!(weight_after_N >= 0.0))
    impossible(event, before[variable_id("TIME")],
               fmt::format("it leaves a weight of {} (before it: {})",
                           quantity_text(weight_after_N, Dimension::force, units),
                           quantity_text(weight_before_N, Dimension::force, units)));
  x[dynamics::kMassIndex] = weight_after_N / kStandardGravity_m_s2;
  double& consumed_N = x[dynamics::kPropellantConsumedIndex];
  if (mass.consumed_start_N) consumed_N = *mass.consumed_start_N;
  else consumed_N += propellant_gone_N;
  return MassChange{.jettisoned_N = weight_before_N - weight_after_N};
}

ImpulseChange apply_event_impulse(const EventSettings& event, const dynamics::FlightModel& model, double t,
                                  UnitSystem units, std::vector<double>& x) {
  if (!event.impulse) return {};
  const dynamics::ImpulseSpec& spec = *event.impulse;
  const double weight_N = x[dynamics::kMassIndex] * kStandardGravity_m_s2;
  if (spec.propellant_N && !(*spec.propellant_N < weight_N))
    impossible(event, t,
               fmt::format("the impulse burns WPDELV = {} of a vehicle of {}",
                           quantity_text(*spec.propellant_N, Dimension::force, units),
                           quantity_text(weight_N, Dimension::force, units)));
  const dynamics::ImpulseResult result = dynamics::apply_impulse(model, t, x, spec);
  return ImpulseChange{.delta_v_m_s = result.delta_v_m_s, .propellant_N = result.propellant_N};
}

}  // namespace openpost::sim
