#include "openpost/input/heating_settings.hpp"

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "deck_builder.hpp"
#include "choices.hpp"
#include "openpost/input/deck_tables.hpp"
#include "openpost/input/schema.hpp"

namespace openpost::input {
namespace {

vehicle::HeatRateOption option_of(const InputSet& inputs) {
  return choice(inputs, input_id("HEATOP"), choices::kHeatRateOptions);
}

std::array<double, vehicle::kHeatingPanelCount> panel_values(const InputSet& inputs, InputId id) {
  std::array<double, vehicle::kHeatingPanelCount> values{};
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = inputs.real(id, i + 1).value_or(0.0);
  return values;
}


}  // namespace

vehicle::HeatingSettings heating_settings(const Deck& deck, const InputSet& inputs) {
  vehicle::HeatingSettings settings;
  settings.option = option_of(inputs);
  settings.nose_radius_m = inputs.real(input_id("RNOSE")).value_or(settings.nose_radius_m);
  settings.reference.density_kg_m3 = inputs.real_or_default(input_id("RHOHT"));
  settings.reference.speed_m_s = inputs.real_or_default(input_id("VCHT"));
  settings.heat_rate_tables = tables_named(deck, inputs, input_id("HEATT"));
  settings.factor_tables = tables_named(deck, inputs, input_id("HFACT"));
  settings.panel_heat_ratios = panel_values(inputs, input_id("HRATIO"));
  settings.panel_unit_weights_N_m2 = panel_values(inputs, input_id("PANWA"));
  settings.panel_areas_m2 = panel_values(inputs, input_id("PANA"));
  return settings;
}

void check_heating(const Deck& deck, Diagnostics& out) {
  for (const Phase& p : deck.phases) {
    if (!sets_input_in(p, {"heating"})) continue;
    Diagnostics found;
    (void)vehicle::make_heating(heating_settings(deck, p.inputs), found);
    const InputValue* option = p.inputs.find(input_id("HEATOP"));
    for (Diagnostic d : found.items()) {
      if (d.loc.line == 0) d.loc = option ? option->loc : p.loc;  // table problems carry the table's place
      d.key_path = fmt::format("{} / {}", phase_label(p), d.key_path.empty() ? "HEATOP" : d.key_path);
      out.add(std::move(d));
    }
  }
}

}  // namespace openpost::input
