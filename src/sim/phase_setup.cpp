#include "phase_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <variant>

#include "openpost/atmosphere/factory.hpp"
#include "openpost/input/environment_settings.hpp"
#include "openpost/input/schema.hpp"
#include "openpost/dynamics/equations_of_motion.hpp"
#include "openpost/planet/gravity_field.hpp"
#include "openpost/sim/messages.hpp"

namespace openpost::sim {
namespace {

using input::input_id;

using messages::number_text;

// The table names of array input `id` (CDT(1..8), ...), skipping unset and '' elements.
std::vector<math::TableSpec> tables_named(const input::Deck& deck, const input::InputSet& inputs, input::InputId id) {
  std::vector<math::TableSpec> specs;
  const input::InputValue* value = inputs.find(id);
  if (!value) return specs;
  for (std::size_t e = 1; e <= value->elements.size(); ++e) {
    const std::optional<std::string> name = inputs.text(id, e);
    if (!name || name->empty()) continue;
    if (const input::DeckTable* table = deck.find_table(*name)) specs.push_back(table->spec);
  }
  return specs;
}

std::optional<vehicle::AerodynamicsModel> aerodynamics(const input::Deck& deck, const input::InputSet& inputs,
                                                       Diagnostics& out) {
  vehicle::AerodynamicsSettings settings;
  const std::string form = inputs.text(input_id("AERO")).value_or("NONE");
  settings.form = form == "LIFTDRAG"      ? vehicle::AeroForm::lift_drag
                  : form == "AXIALNORMAL" ? vehicle::AeroForm::axial_normal
                                          : vehicle::AeroForm::none;
  settings.reference_area_m2 = inputs.real(input_id("SREF")).value_or(0.0);
  settings.reference_length_m = inputs.real(input_id("LREF")).value_or(0.0);
  const bool lift_drag = settings.form == vehicle::AeroForm::lift_drag;
  settings.drag_or_axial = tables_named(deck, inputs, lift_drag ? input_id("CDT") : input_id("CAT"));
  settings.lift_or_normal = tables_named(deck, inputs, lift_drag ? input_id("CLT") : input_id("CNT"));
  settings.side = tables_named(deck, inputs, input_id("CYT"));
  return vehicle::make_aerodynamics(settings, out);
}

// The coefficient tables are evaluated before the forces: none may take a force or acceleration
// (they are computed from the tables themselves).
bool check_table_arguments(const vehicle::AerodynamicsModel& aero, const input::Phase& phase, Diagnostics& out) {
  bool ok = true;
  for (const vehicle::CoefficientSum* sum : {&aero.drag_or_axial, &aero.lift_or_normal, &aero.side})
    for (const vehicle::CoefficientTable& table : sum->tables()) {
      std::vector<VariableId> read = table.arguments;
      if (table.multiplier_variable) read.push_back(*table.multiplier_variable);
      for (VariableId v : read)
        if (variable_info(v).category == "forces") {
          Diagnostic d = make_diagnostic(messages::table_reads_forces,
                                         std::visit([](const auto& t) { return t.name(); }, table.table),
                                         variable_info(v).name, number_text(phase.event_number));
          d.loc = phase.loc;
          out.add(std::move(d));
          ok = false;
        }
    }
  return ok;
}

dynamics::HoldDown hold_down(const input::InputSet& inputs) {
  const std::string option = inputs.text(input_id("HOLDDN")).value_or("NONE");
  if (option == "VERTICAL") return dynamics::HoldDown::vertical;
  if (option == "HORIZONTAL") return dynamics::HoldDown::horizontal;
  return dynamics::HoldDown::none;
}

std::vector<VariableId> variables_of(const input::InputSet& inputs, input::InputId id) {
  std::vector<VariableId> ids;
  if (const input::InputValue* value = inputs.find(id))
    for (std::size_t e = 1; e <= value->elements.size(); ++e)
      if (const std::optional<VariableId> v = inputs.variable(id, e)) ids.push_back(*v);
  return ids;
}

}  // namespace

std::optional<PhaseSetup> build_phase(const input::Deck& deck, const input::Phase& phase, double start_time_s,
                                      const Vec3& initial_position_E_m, Diagnostics& out) {
  const input::InputSet& inputs = phase.inputs;
  const std::size_t errors_before = out.error_count();
  const std::optional<input::EnvironmentSettings> environment = input::environment_settings(deck, phase, out);
  std::optional<vehicle::AerodynamicsModel> aero = aerodynamics(deck, inputs, out);
  std::optional<atmosphere::Wind> wind;
  std::unique_ptr<atmosphere::Atmosphere> air;
  if (environment) {
    wind = atmosphere::make_wind(environment->wind, out);
    air = atmosphere::make_atmosphere(environment->atmosphere, out);
  }
  if (!environment || !aero || !wind || !air || out.error_count() > errors_before) return std::nullopt;

  PhaseSetup setup{
      .model = dynamics::FlightModel{
          .planet = environment->planet,
          .spheroid = planet::Spheroid(environment->planet),
          .gravity = planet::make_gravity_field(environment->gravity, environment->planet),
          .atmosphere = std::move(air),
          .wind = *wind,
          .wind_argument = find_variable(wind->argument_name()).value_or(variable_id("ALTITO")),
          .aerodynamics = std::move(*aero),
          .attitude = dynamics::make_aerodynamic_attitude(inputs.real(input_id("ALPHA")).value_or(0.0),
                                                          inputs.real(input_id("BETA")).value_or(0.0),
                                                          inputs.real(input_id("BNKANG")).value_or(0.0)),
          .hold_down = hold_down(inputs),
          .integrands = variables_of(inputs, input_id("INTGV")),
          .derivative_needs_auxiliary = false,
          .phase_start_time_s = start_time_s,
          .initial_position_E_m = initial_position_E_m,
      },
      .integrator = inputs.text(input_id("INTEG")).value_or("RK4") == "RK8" ? IntegratorKind::rk8 : IntegratorKind::rk4,
      .step_s = inputs.real(input_id("DT")).value_or(1.0),
      .print_variables = variables_of(inputs, input_id("PRNT")),
      .print_interval_s = inputs.real(input_id("PRNC")).value_or(0.0),
      .max_time_s = inputs.real(input_id("MAXTIM")),
      .max_altitude_m = inputs.real(input_id("ALTMAX")),
      .min_altitude_m = inputs.real(input_id("ALTMIN")),
  };
  if (!check_table_arguments(setup.model.aerodynamics, phase, out)) return std::nullopt;
  std::vector<VariableId> read = setup.model.integrands;
  read.push_back(setup.model.wind_argument);
  for (const vehicle::CoefficientSum* sum :
       {&setup.model.aerodynamics.drag_or_axial, &setup.model.aerodynamics.lift_or_normal, &setup.model.aerodynamics.side})
    for (const vehicle::CoefficientTable& table : sum->tables()) {
      read.insert(read.end(), table.arguments.begin(), table.arguments.end());
      if (table.multiplier_variable) read.push_back(*table.multiplier_variable);
    }
  setup.model.derivative_needs_auxiliary = std::any_of(read.begin(), read.end(), dynamics::is_auxiliary_variable);
  return setup;
}

}  // namespace openpost::sim
