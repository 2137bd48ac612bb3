#include "trim_builder.hpp"

#include "choices.hpp"
#include "openpost/input/deck_tables.hpp"
#include "openpost/input/schema.hpp"

namespace openpost::scenario {

using input::input_id;

std::optional<vehicle::TrimModel> trim(const input::Deck& deck, const input::InputSet& inputs,
                                       const vehicle::AerodynamicsModel& aero,
                                       const vehicle::PropulsionModel& propulsion, Diagnostics& out) {
  vehicle::TrimSettings settings;
  settings.planes = input::choice(inputs, input_id("TRIM"), choices::kTrimPlanes);
  settings.mode = input::choice(inputs, input_id("TRIMOD"), choices::kTrimModes);
  settings.cg_R_m = {inputs.real(input_id("XCG")), inputs.real(input_id("YCG")), inputs.real(input_id("ZCG"))};
  settings.cg_tables = {input::table_named(deck, inputs, input_id("XCGT")), input::table_named(deck, inputs, input_id("YCGT")),
                        input::table_named(deck, inputs, input_id("ZCGT"))};
  settings.aero_reference_R_m = {inputs.real_or_default(input_id("XREF")),
                                 inputs.real_or_default(input_id("YREF")),
                                 inputs.real_or_default(input_id("ZREF"))};
  settings.pitch_moment_tables = input::tables_named(deck, inputs, input_id("CMT"));
  settings.yaw_moment_tables = input::tables_named(deck, inputs, input_id("CLNT"));
  settings.pitch_limit_rad = inputs.real_or_default(input_id("TRIMLP"));
  settings.yaw_limit_rad = inputs.real_or_default(input_id("TRIMLY"));
  settings.tolerance = inputs.real_or_default(input_id("TRIMTL"));
  if (const std::optional<std::int64_t> n = inputs.integer(input_id("TRIMIT")))
    settings.max_iterations = static_cast<std::size_t>(*n);
  return vehicle::make_trim(settings, aero, propulsion, out);
}

}  // namespace openpost::scenario
