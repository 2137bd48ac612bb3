#pragma once
// The settings of the auxiliary calculations of manual Section VII from the deck (STYLE.md P2),
// as the auxiliary domain's own structs: the range reference (RNGEVT, RNGREF, RNGAZ), the tracking
// stations (TKLAT, TKLON, TRKHT, TKMASK, TKFREQ), the Sun (GHA, GHAS, DECS or EPOCH) and the
// target vehicle's initial state (XIT ... VZIT or ALTPT ... TRUANT). docs/auxiliary.md.

#include <array>
#include <optional>
#include <variant>

#include "openpost/auxiliary/range.hpp"
#include "openpost/auxiliary/sun.hpp"
#include "openpost/auxiliary/tracking.hpp"
#include "openpost/core/catalog/auxiliary_variables.hpp"
#include "openpost/core/linear_algebra.hpp"
#include "openpost/input/deck.hpp"

namespace openpost::input {

// From the first event's inputs.
[[nodiscard]] auxiliary::RangeReferenceSettings range_reference_settings(const Deck& deck);

using TrackingStations = std::array<std::optional<auxiliary::TrackingStation>, openpost::catalog::kTrackingStationCount>;

// Station i where TKLAT(i) or TKLON(i) is set in the phase's inputs.
[[nodiscard]] TrackingStations tracking_stations(const InputSet& inputs);
[[nodiscard]] std::array<double, 3> link_frequencies_MHz(const InputSet& inputs);

// GHA, GHAS, DECS, or those of EPOCH (checked by check_auxiliary), from the first event's inputs.
[[nodiscard]] auxiliary::SunSettings sun_settings(const InputSet& first_event);

// The target vehicle at TIME = 0: inertial components, or its orbit (altitudes above the surface
// radius below the perigee, as ALTP and ALTA).
struct TargetCartesian {
  Vec3 r_I_m = Vec3::Zero();
  Vec3 v_I_m_s = Vec3::Zero();
};
struct TargetOrbit {
  double perigee_altitude_m = 0.0;
  double apogee_altitude_m = 0.0;
  double inclination_rad = 0.0;
  double lan_rad = 0.0;
  double arg_perigee_rad = 0.0;
  double true_anomaly_rad = 0.0;
};
using TargetStart = std::variant<TargetCartesian, TargetOrbit>;

// Nothing when the deck flies no target vehicle.
[[nodiscard]] std::optional<TargetStart> target_start(const InputSet& first_event);

}  // namespace openpost::input
