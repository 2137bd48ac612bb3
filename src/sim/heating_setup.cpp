#include "heating_setup.hpp"

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "openpost/input/schema.hpp"

namespace openpost::sim {
namespace {

using input::input_id;

vehicle::HeatRateOption option_of(const input::InputSet& inputs) {
  const std::string name = inputs.text(input_id("HEATOP")).value_or("NONE");
  for (vehicle::HeatRateOption option :
       {vehicle::HeatRateOption::chapman, vehicle::HeatRateOption::table, vehicle::HeatRateOption::modified_chapman,
        vehicle::HeatRateOption::turbulent, vehicle::HeatRateOption::centerline})
    if (name == vehicle::heat_rate_option_name(option)) return option;
  return vehicle::HeatRateOption::none;
}

// The tables array input `name` (HEATT(1..8), HFACT(1..8)) names, skipping unset and '' elements.
std::vector<math::TableSpec> tables_named(const input::Deck& deck, const input::InputSet& inputs, input::InputId id) {
  std::vector<math::TableSpec> specs;
  const input::InputValue* value = inputs.find(id);
  if (!value) return specs;
  for (std::size_t e = 1; e <= value->elements.size(); ++e) {
    const std::optional<std::string> table = inputs.text(id, e);
    if (!table || table->empty()) continue;
    if (const input::DeckTable* found = deck.find_table(*table)) specs.push_back(found->spec);
  }
  return specs;
}

std::array<double, vehicle::kHeatingPanelCount> panel_values(const input::InputSet& inputs, input::InputId id) {
  std::array<double, vehicle::kHeatingPanelCount> values{};
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = inputs.real(id, i + 1).value_or(0.0);
  return values;
}

}  // namespace

std::optional<vehicle::HeatingModel> heating(const input::Deck& deck, const input::InputSet& inputs,
                                             Diagnostics& out) {
  vehicle::HeatingSettings settings;
  settings.option = option_of(inputs);
  settings.nose_radius_m = inputs.real(input_id("RNOSE")).value_or(settings.nose_radius_m);
  settings.reference.density_kg_m3 = inputs.real(input_id("RHOHT")).value_or(settings.reference.density_kg_m3);
  settings.reference.speed_m_s = inputs.real(input_id("VCHT")).value_or(settings.reference.speed_m_s);
  settings.heat_rate_tables = tables_named(deck, inputs, input_id("HEATT"));
  settings.factor_tables = tables_named(deck, inputs, input_id("HFACT"));
  settings.panel_heat_ratios = panel_values(inputs, input_id("HRATIO"));
  settings.panel_unit_weights_N_m2 = panel_values(inputs, input_id("PANWA"));
  settings.panel_areas_m2 = panel_values(inputs, input_id("PANA"));
  return vehicle::make_heating(settings, out);
}

}  // namespace openpost::sim
