#include "openpost/input/propulsion_settings.hpp"

#include <fmt/format.h>

#include "deck_builder.hpp"
#include "choices.hpp"
#include "openpost/input/deck_tables.hpp"
#include "openpost/input/schema.hpp"

namespace openpost::input {
namespace {

constexpr std::array kEngineData{input_id("TVAC"), input_id("TVACT"), input_id("ISPV"),
                                 input_id("WDOTT"), input_id("TJT"),   input_id("WDJT")};

// The first of engine i's thrust or flow inputs that is given, if any.
const InputValue* engine_data(const InputSet& inputs, std::size_t i) {
  for (InputId id : kEngineData)
    if (inputs.element(id, i)) return inputs.find(id);
  return nullptr;
}

}  // namespace

vehicle::PropulsionSettings propulsion_settings(const Deck& deck, const InputSet& inputs) {
  vehicle::PropulsionSettings settings;
  settings.throttle = inputs.real_or_default(input_id("ETA"));
  settings.throttle_table = table_named(deck, inputs, input_id("ETAT"));
  settings.thrust_scale = inputs.real_or_default(input_id("THRSCL"));
  settings.isp_scale = inputs.real_or_default(input_id("ISPSCL"));
  for (std::size_t i = 1; i <= vehicle::kMaxEngines; ++i) {
    if (!engine_data(inputs, i)) continue;
    vehicle::EngineSettings e;
    e.number = i;
    e.kind = choice(inputs, input_id("ENGMOD"), choices::kEngineKinds, i);
    e.on = inputs.logical_or_default(input_id("ENGON"), i);
    e.vacuum_thrust_N = inputs.real(input_id("TVAC"), i);
    e.vacuum_thrust_table = table_named(deck, inputs, input_id("TVACT"), i);
    e.vacuum_isp_s = inputs.real(input_id("ISPV"), i);
    e.flow_rate_table = table_named(deck, inputs, input_id("WDOTT"), i);
    e.exit_area_m2 = inputs.real_or_default(input_id("AE"), i);
    e.corrected_thrust_table = table_named(deck, inputs, input_id("TJT"), i);
    e.corrected_flow_table = table_named(deck, inputs, input_id("WDJT"), i);
    e.incidence_pitch_rad = inputs.real_or_default(input_id("ENGIP"), i);
    e.incidence_yaw_rad = inputs.real_or_default(input_id("ENGIY"), i);
    e.gimbal_point_R_m = {inputs.real_or_default(input_id("XENG"), i), inputs.real_or_default(input_id("YENG"), i),
                          inputs.real_or_default(input_id("ZENG"), i)};
    e.trims = inputs.logical_or_default(input_id("ENGTRM"), i);
    settings.engines.push_back(std::move(e));
  }
  return settings;
}

void check_propulsion(const Deck& deck, Diagnostics& out) {
  for (const Phase& p : deck.phases) {
    if (!sets_input_in(p, {"propulsion"})) continue;
    Diagnostics found;
    const vehicle::PropulsionSettings settings = propulsion_settings(deck, p.inputs);
    (void)vehicle::make_propulsion(settings, found);
    for (Diagnostic d : found.items()) {
      // An engine's problem is placed at its data; a table's carries the table's place.
      if (d.loc.line == 0) {
        const InputValue* where = nullptr;
        for (const vehicle::EngineSettings& e : settings.engines)
          if (!where && d.message.find(fmt::format("engine {} ", e.number)) != std::string::npos)
            where = engine_data(p.inputs, e.number);
        d.loc = where ? where->loc : p.loc;
      }
      d.key_path = fmt::format("{} / {}", phase_label(p), d.key_path.empty() ? "engines" : d.key_path);
      out.add(std::move(d));
    }
  }
}

}  // namespace openpost::input
