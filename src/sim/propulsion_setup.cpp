#include "propulsion_setup.hpp"

#include "openpost/input/schema.hpp"

namespace openpost::sim {
namespace {

using input::input_id;

std::optional<math::TableSpec> table_of(const input::Deck& deck, const input::InputSet& inputs, input::InputId id,
                                        std::size_t element = 1) {
  const std::optional<std::string> name = inputs.text(id, element);
  if (!name || name->empty()) return std::nullopt;
  const input::DeckTable* table = deck.find_table(*name);
  return table ? std::optional<math::TableSpec>(table->spec) : std::nullopt;
}

// Whether any thrust or flow data of engine i is given (then make_propulsion checks they are complete).
bool engine_data_given(const input::InputSet& inputs, std::size_t i) {
  for (input::InputId id : {input_id("TVAC"), input_id("TVACT"), input_id("ISPV"), input_id("WDOTT"), input_id("TJT"),
                            input_id("WDJT")})
    if (inputs.element(id, i)) return true;
  return false;
}

}  // namespace

std::optional<vehicle::PropulsionModel> propulsion(const input::Deck& deck, const input::InputSet& inputs,
                                                   Diagnostics& out) {
  vehicle::PropulsionSettings settings;
  settings.throttle = inputs.real(input_id("ETA")).value_or(1.0);
  settings.throttle_table = table_of(deck, inputs, input_id("ETAT"));
  for (std::size_t i = 1; i <= vehicle::kMaxEngines; ++i) {
    vehicle::EngineSettings e;
    e.number = i;
    e.kind = inputs.text(input_id("ENGMOD"), i).value_or("ROCKET") == "JET" ? vehicle::EngineKind::jet
                                                                          : vehicle::EngineKind::rocket;
    e.on = inputs.logical(input_id("ENGON"), i).value_or(true);
    e.vacuum_thrust_N = inputs.real(input_id("TVAC"), i);
    e.vacuum_thrust_table = table_of(deck, inputs, input_id("TVACT"), i);
    e.vacuum_isp_s = inputs.real(input_id("ISPV"), i);
    e.flow_rate_table = table_of(deck, inputs, input_id("WDOTT"), i);
    e.exit_area_m2 = inputs.real(input_id("AE"), i).value_or(0.0);
    e.corrected_thrust_table = table_of(deck, inputs, input_id("TJT"), i);
    e.corrected_flow_table = table_of(deck, inputs, input_id("WDJT"), i);
    e.incidence_pitch_rad = inputs.real(input_id("ENGIP"), i).value_or(0.0);
    e.incidence_yaw_rad = inputs.real(input_id("ENGIY"), i).value_or(0.0);
    if (engine_data_given(inputs, i)) settings.engines.push_back(std::move(e));
  }
  return vehicle::make_propulsion(settings, out);
}

}  // namespace openpost::sim
