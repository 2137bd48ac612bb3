#include "openpost/input/auxiliary_settings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string>

#include "deck_builder.hpp"
#include "choices.hpp"
#include "openpost/auxiliary/epoch.hpp"
#include "openpost/input/deck_messages.hpp"
#include "openpost/input/schema.hpp"

namespace openpost::input {
namespace {

const SourceLoc& loc_in(const Phase& phase, InputId id) {
  const InputValue* value = phase.inputs.find(id);
  return value ? value->loc : phase.loc;
}

}  // namespace

auxiliary::RangeReferenceSettings range_reference_settings(const Deck& deck) {
  const InputSet& first = deck.phases.front().inputs;
  auxiliary::RangeReferenceSettings settings;
  settings.event_number = first.real(input_id("RNGEVT")).value_or(deck.phases.front().event_number);
  settings.frame = choice(first, input_id("RNGREF"), choices::kRangeReferenceFrames);
  settings.heading_rad = first.real(input_id("RNGAZ"));
  return settings;
}

TrackingStations tracking_stations(const InputSet& inputs) {
  TrackingStations stations;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const std::optional<double> lat = inputs.real(input_id("TKLAT"), i + 1);
    const std::optional<double> lon = inputs.real(input_id("TKLON"), i + 1);
    if (!lat && !lon) continue;
    stations[i] = auxiliary::TrackingStation{
        .geodetic_lat_rad = lat.value_or(0.0),
        .lon_rad = lon.value_or(0.0),
        .height_m = inputs.real_or_default(input_id("TRKHT"), i + 1),
        .elevation_mask_rad = inputs.real_or_default(input_id("TKMASK"), i + 1),
    };
  }
  return stations;
}

std::array<double, 3> link_frequencies_MHz(const InputSet& inputs) {
  std::array<double, 3> frequencies = auxiliary::kDefaultLinkFrequencies_MHz;
  for (std::size_t j = 0; j < frequencies.size(); ++j)
    frequencies[j] = inputs.real(input_id("TKFREQ"), j + 1).value_or(frequencies[j]);
  return frequencies;
}

auxiliary::SunSettings sun_settings(const InputSet& first_event) {
  if (const std::optional<std::string> text = first_event.text(input_id("EPOCH")))
    if (const std::optional<auxiliary::CalendarEpoch> epoch = auxiliary::parse_epoch(*text))
      return auxiliary::sun_settings_at(*epoch);
  return {
      .greenwich_hour_angle_rad = first_event.real(input_id("GHA")).value_or(0.0),
      .sun_greenwich_hour_angle_rad = first_event.real(input_id("GHAS")).value_or(0.0),
      .sun_declination_rad = first_event.real(input_id("DECS")).value_or(0.0),
  };
}

std::optional<TargetStart> target_start(const InputSet& first_event) {
  constexpr std::array kCartesian{input_id("XIT"), input_id("YIT"), input_id("ZIT"),
                                  input_id("VXIT"), input_id("VYIT"), input_id("VZIT")};
  const auto component = [&](std::size_t i) { return first_event.real(kCartesian[i]).value_or(0.0); };
  if (std::ranges::any_of(kCartesian, [&](InputId id) { return first_event.has(id); }))
    return TargetCartesian{
        .r_I_m = Vec3(component(0), component(1), component(2)),
        .v_I_m_s = Vec3(component(3), component(4), component(5)),
    };
  const std::optional<double> perigee = first_event.real(input_id("ALTPT"));
  if (!perigee) return std::nullopt;
  return TargetOrbit{
      .perigee_altitude_m = *perigee,
      .apogee_altitude_m = first_event.real(input_id("ALTAT")).value_or(*perigee),
      .inclination_rad = first_event.real_or_default(input_id("INCT")),
      .lan_rad = first_event.real_or_default(input_id("LANT")),
      .arg_perigee_rad = first_event.real_or_default(input_id("ARGPT")),
      .true_anomaly_rad = first_event.real_or_default(input_id("TRUANT")),
  };
}

void check_auxiliary(const Deck& deck, Diagnostics& out) {
  namespace msg = messages;
  const Phase& first = deck.phases.front();
  const InputSet& inputs = first.inputs;
  if (const std::optional<double> event = inputs.real(input_id("RNGEVT")); event && !deck.find_phase(*event))
    report(out, make_diagnostic(msg::kRangeEventMissing, *event), loc_in(first, input_id("RNGEVT")),
           fmt::format("{} / RNGEVT", phase_label(first)), expected_event_numbers(deck.phases));
  if (const std::optional<std::string> text = inputs.text(input_id("EPOCH"))) {
    if (!auxiliary::parse_epoch(*text))
      report(out, make_diagnostic(msg::kEpochMalformed, *text), loc_in(first, input_id("EPOCH")),
             fmt::format("{} / EPOCH", phase_label(first)), "a UTC date and time 'YYYY-MM-DDTHH:MM:SS.sss'");
    for (std::string_view angle : {"GHA", "GHAS", "DECS"})
      if (const InputId id = find_input(GroupKind::gendat, angle).value(); inputs.has(id))
        report(out, make_diagnostic(msg::kEpochWithSunAngles, angle), loc_in(first, id),
               fmt::format("{} / {}", phase_label(first), angle), "EPOCH alone, or GHA, GHAS and DECS without it");
  }
}

}  // namespace openpost::input
