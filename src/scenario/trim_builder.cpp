#include "trim_builder.hpp"

#include <string>

#include "openpost/input/deck_tables.hpp"
#include "openpost/input/schema.hpp"

namespace openpost::scenario {
namespace {

using input::input_id;

vehicle::TrimPlanes planes_of(const input::InputSet& inputs) {
  const std::string name = inputs.text(input_id("TRIM")).value_or("NONE");
  for (vehicle::TrimPlanes planes : {vehicle::TrimPlanes::pitch, vehicle::TrimPlanes::yaw, vehicle::TrimPlanes::both})
    if (name == vehicle::trim_planes_name(planes)) return planes;
  return vehicle::TrimPlanes::none;
}

}  // namespace

std::optional<vehicle::TrimModel> trim(const input::Deck& deck, const input::InputSet& inputs,
                                       const vehicle::AerodynamicsModel& aero,
                                       const vehicle::PropulsionModel& propulsion, Diagnostics& out) {
  vehicle::TrimSettings settings;
  settings.planes = planes_of(inputs);
  settings.mode = inputs.text(input_id("TRIMOD")).value_or("ENGINES") == "FLAPS" ? vehicle::TrimMode::flaps
                                                                                 : vehicle::TrimMode::engines;
  settings.cg_R_m = {inputs.real(input_id("XCG")), inputs.real(input_id("YCG")), inputs.real(input_id("ZCG"))};
  settings.cg_tables = {input::table_named(deck, inputs, input_id("XCGT")), input::table_named(deck, inputs, input_id("YCGT")),
                        input::table_named(deck, inputs, input_id("ZCGT"))};
  settings.aero_reference_R_m = {inputs.real(input_id("XREF")).value_or(0.0),
                                 inputs.real(input_id("YREF")).value_or(0.0),
                                 inputs.real(input_id("ZREF")).value_or(0.0)};
  settings.pitch_moment_tables = input::tables_named(deck, inputs, input_id("CMT"));
  settings.yaw_moment_tables = input::tables_named(deck, inputs, input_id("CLNT"));
  settings.pitch_limit_rad = inputs.real(input_id("TRIMLP")).value_or(settings.pitch_limit_rad);
  settings.yaw_limit_rad = inputs.real(input_id("TRIMLY")).value_or(settings.yaw_limit_rad);
  settings.tolerance = inputs.real(input_id("TRIMTL")).value_or(settings.tolerance);
  if (const std::optional<std::int64_t> n = inputs.integer(input_id("TRIMIT")))
    settings.max_iterations = static_cast<std::size_t>(*n);
  return vehicle::make_trim(settings, aero, propulsion, out);
}

}  // namespace openpost::scenario
