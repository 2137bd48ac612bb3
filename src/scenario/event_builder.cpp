#include "event_builder.hpp"

#include <span>
#include <string>

#include "openpost/input/schema.hpp"
#include "choices.hpp"
#include "openpost/vehicle/coefficient_sum.hpp"

namespace openpost::scenario {

using input::input_id;

sim::MassEvent mass_event(const input::Deck& deck, const input::Phase& group, const input::InputSet& inputs,
                          const input::InputSet& previous, Diagnostics& out) {
  const input::InputSet& own = group.own_inputs;
  sim::MassEvent mass;
  if (own.set_here(input_id("WGTSG")) || own.set_here(input_id("WPLD")))
    mass.new_stage_weight_N = inputs.real(input_id("WGTSG")).value_or(0.0) + inputs.real_or_default(input_id("WPLD"));
  if (own.set_here(input_id("WJETT"))) {
    mass.jettison_N = own.real(input_id("WJETT")).value_or(0.0);
  } else if (const std::optional<std::string> name = own.text(input_id("MFRACT")); name && !name->empty()) {
    // An undefined table is the deck reader's error; the table is built here.
    if (const input::DeckTable* table = deck.find_table(*name)) {
      Diagnostics problems;
      mass.mass_fraction =
          vehicle::make_coefficient_sum("MFRACT", std::span<const math::TableSpec>(&table->spec, 1), problems);
      for (Diagnostic d : problems.items()) {
        if (!d.loc.line) d.loc = own.find(input_id("MFRACT"))->loc;
        out.add(std::move(d));
      }
      mass.mass_fraction_table = *name;
      mass.propellant_loaded_before_N = previous.real(input_id("WPROPI")).value_or(0.0);
    }
  }
  mass.propellant_jettison = input::choice(own, input_id("JETPRP"), choices::kPropellantJettison);
  mass.propellant_event = own.real(input_id("JETPEV")).value_or(0.0);
  if (own.set_here(input_id("WPC0"))) mass.consumed_start_N = own.real(input_id("WPC0")).value_or(0.0);
  else if (own.set_here(input_id("WPROPI"))) mass.consumed_start_N = 0.0;
  return mass;
}

std::optional<dynamics::ImpulseSpec> event_impulse(const input::Phase& group) {
  const input::InputSet& own = group.own_inputs;
  dynamics::ImpulseSpec spec;
  spec.delta_v_m_s = own.real(input_id("DELV"));
  spec.propellant_N = own.real(input_id("WPDELV"));
  if (!spec.delta_v_m_s && !spec.propellant_N) return std::nullopt;
  spec.isp_s = own.real(input_id("ISPDV")).value_or(0.0);
  spec.incidence_pitch_rad = own.real_or_default(input_id("DVINCP"));
  spec.incidence_yaw_rad = own.real_or_default(input_id("DVINCY"));
  return spec;
}

}  // namespace openpost::scenario
