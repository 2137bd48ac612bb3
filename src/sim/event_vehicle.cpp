#include "event_vehicle.hpp"

#include <fmt/format.h>

#include "openpost/core/constants.hpp"
#include "openpost/dynamics/impulse.hpp"
#include "openpost/dynamics/state_layout.hpp"
#include "openpost/input/schema.hpp"
#include "openpost/sim/messages.hpp"
#include "openpost/vehicle/coefficient_sum.hpp"

namespace openpost::sim {
namespace {

using input::input_id;
using messages::first_error_text;
using messages::number_text;

[[noreturn]] void impossible(const input::Phase& group, double t, std::string what) {
  Diagnostic d = make_diagnostic(messages::mass_change_invalid, number_text(group.event_number), number_text(t), what);
  d.loc = group.loc;
  throw DiagnosticError(std::move(d));
}

// W_jett of Eq. V-2: WJETT, or from the mass-fraction table (Eq. V-5) at the event.
double jettison_weight(const input::Deck& deck, const input::Phase& group, const input::InputSet& previous,
                       const VariableValues& before) {
  const input::InputSet& own = group.own_inputs;
  if (own.set_here(input_id("WJETT"))) return own.real(input_id("WJETT")).value_or(0.0);
  const std::optional<std::string> name = own.text(input_id("MFRACT"));
  if (!name || name->empty()) return 0.0;
  const input::DeckTable* table = deck.find_table(*name);
  if (!table) return 0.0;  // the deck reader reports an undefined table
  Diagnostics problems;
  const std::optional<vehicle::CoefficientSum> fraction =
      vehicle::make_coefficient_sum("MFRACT", std::span<const math::TableSpec>(&table->spec, 1), problems);
  if (!fraction) impossible(group, before[variable_id("TIME")], first_error_text(problems));
  const double lambda = fraction->evaluate(before);
  if (!(lambda > 0.0 && lambda <= 1.0))
    impossible(group, before[variable_id("TIME")], fmt::format("the mass fraction from table '{}' is {}; it must be in (0, 1]", *name, lambda));
  return previous.real(input_id("WPROPI")).value_or(0.0) * (1.0 / lambda - 1.0);
}

// W_PR of Eq. V-2: the propellant remaining now, or at an earlier event (JETPRP, JETPEV).
double propellant_jettisoned(const input::Phase& group, const VariableValues& before,
                             std::span<const EventOccurrence> history) {
  const input::InputSet& own = group.own_inputs;
  const std::string option = own.text(input_id("JETPRP")).value_or("NONE");
  if (option == "NOW") return before[variable_id("WPROP")];
  if (option != "EVENT") return 0.0;
  const double event = own.real(input_id("JETPEV")).value_or(0.0);
  for (auto it = history.rbegin(); it != history.rend(); ++it)
    if (it->number == event) return it->values[variable_id("WPROP")];
  impossible(group, before[variable_id("TIME")], fmt::format("JETPEV = {} names an event that has not occurred", number_text(event)));
}

}  // namespace

MassChange apply_event_mass(const input::Deck& deck, const input::Phase& group, const input::InputSet& inputs,
                            const input::InputSet& previous, const VariableValues& before,
                            std::span<const EventOccurrence> history, std::vector<double>& x) {
  const input::InputSet& own = group.own_inputs;
  const double weight_before_N = x[dynamics::kMassIndex] * kStandardGravity_m_s2;
  double weight_after_N = weight_before_N;
  double propellant_gone_N = 0.0;
  if (own.set_here(input_id("WGTSG")) || own.set_here(input_id("WPLD"))) {
    weight_after_N = inputs.real(input_id("WGTSG")).value_or(0.0) + inputs.real(input_id("WPLD")).value_or(0.0);  // Eq. V-1
  } else {
    propellant_gone_N = propellant_jettisoned(group, before, history);
    weight_after_N = weight_before_N - jettison_weight(deck, group, previous, before) - propellant_gone_N;  // Eq. V-2
  }
  if (!(weight_after_N >= 0.0))
    impossible(group, before[variable_id("TIME")], fmt::format("it leaves a weight of {} N (before it: {} N)", weight_after_N, weight_before_N));
  x[dynamics::kMassIndex] = weight_after_N / kStandardGravity_m_s2;
  double& consumed_N = x[dynamics::kPropellantConsumedIndex];
  if (own.set_here(input_id("WPC0")))
    consumed_N = own.real(input_id("WPC0")).value_or(0.0);
  else if (own.set_here(input_id("WPROPI")))
    consumed_N = 0.0;
  else
    consumed_N += propellant_gone_N;
  return MassChange{.jettisoned_N = weight_before_N - weight_after_N};
}

ImpulseChange apply_event_impulse(const input::Phase& group, const dynamics::FlightModel& model, double t,
                                  std::vector<double>& x) {
  const input::InputSet& own = group.own_inputs;
  dynamics::ImpulseSpec spec;
  spec.delta_v_m_s = own.real(input_id("DELV"));
  spec.propellant_N = own.real(input_id("WPDELV"));
  if (!spec.delta_v_m_s && !spec.propellant_N) return {};
  spec.isp_s = own.real(input_id("ISPDV")).value_or(0.0);
  spec.incidence_pitch_rad = own.real(input_id("DVINCP")).value_or(0.0);
  spec.incidence_yaw_rad = own.real(input_id("DVINCY")).value_or(0.0);
  const double weight_N = x[dynamics::kMassIndex] * kStandardGravity_m_s2;
  if (spec.propellant_N && !(*spec.propellant_N < weight_N))
    impossible(group, t, fmt::format("the impulse burns WPDELV = {} N of a vehicle of {} N", *spec.propellant_N, weight_N));
  const dynamics::ImpulseResult result = dynamics::apply_impulse(model, t, x, spec);
  return ImpulseChange{.delta_v_m_s = result.delta_v_m_s, .propellant_N = result.propellant_N};
}

}  // namespace openpost::sim
