#include <limits>

#include "auxiliary_outputs.hpp"
#include "openpost/auxiliary/impact.hpp"
#include "openpost/auxiliary/tracking.hpp"
#include "variable_groups.hpp"

namespace openpost::dynamics {
namespace {

using namespace variable_groups;

// The tracking variables of station i (0-based): they follow one another in the dictionary in
// the order TKRNG TKELV TKAZM TKCON TKCLK TKVIS SLOS1 SLOS2 SLOS3 (catalog/auxiliary_variables.hpp).
constexpr std::size_t kTrackingVariablesPerStation = 9;
constexpr std::size_t kFirstTrackingVariable = static_cast<std::size_t>(variable_id("TKRNG1"));
static_assert(static_cast<std::size_t>(variable_id("TKRNG2")) == kFirstTrackingVariable + kTrackingVariablesPerStation);
static_assert(static_cast<std::size_t>(variable_id("SLOS103")) ==
              kFirstTrackingVariable + catalog::kTrackingStationCount * kTrackingVariablesPerStation - 1);

// The stations' heights TRKHT1 .. TRKHT10, after the other tracking variables.
constexpr std::size_t kFirstStationHeight = static_cast<std::size_t>(variable_id("TRKHT1"));
static_assert(static_cast<std::size_t>(variable_id("TRKHT10")) ==
              kFirstStationHeight + catalog::kTrackingStationCount - 1);

VariableId station_variable(std::size_t station, std::size_t k) {
  return static_cast<VariableId>(kFirstTrackingVariable + station * kTrackingVariablesPerStation + k);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

void set_tracking(const FlightModel& model, VariableValues& values) {
  const Vec3 r_I = components(values, kPosition);
  const Mat3 C_BI = body_axes_C_BI(values);
  for (std::size_t i = 0; i < model.auxiliary.stations.size(); ++i) {
    const std::optional<auxiliary::StationSite>& site = model.auxiliary.stations[i];
    std::array<double, kTrackingVariablesPerStation> out;
    out.fill(kNaN);
    if (site) {
      const auxiliary::TrackingLook look = auxiliary::track(*site, r_I, C_BI, values[kTime],
                                                            model.planet.rotation_rate_rad_s,
                                                            model.auxiliary.link_frequencies_MHz);
      out = {look.slant_range_m, look.elevation_rad, look.azimuth_rad, look.cone_rad, look.clock_rad,
             look.visibility_rad, look.space_loss_dB[0], look.space_loss_dB[1], look.space_loss_dB[2]};
    }
    for (std::size_t k = 0; k < out.size(); ++k) values[station_variable(i, k)] = out[k];
    values[static_cast<VariableId>(kFirstStationHeight + i)] = site ? site->height_m : kNaN;
  }
}

void set_impact(const FlightModel& model, VariableValues& values) {
  const double t = values[kTime];
  const std::optional<auxiliary::ImpactPoint> impact =
      auxiliary::predict_impact(model.spheroid, model.planet.mu_m3_s2, model.planet.rotation_rate_rad_s,
                                components(values, kPosition), components(values, kVelocity), t,
                                model.auxiliary.impact_height_m);
  values[variable_id("IMPACT")] = impact ? 1.0 : 0.0;
  values[variable_id("TFIMP")] = impact ? impact->time_of_flight_s : kNaN;
  values[variable_id("TIMP")] = impact ? t + impact->time_of_flight_s : kNaN;
  values[variable_id("GDLIMP")] = impact ? impact->geodetic_lat_rad : kNaN;
  values[variable_id("LONIMP")] = impact ? impact->relative_lon_rad : kNaN;
}

}  // namespace openpost::dynamics
