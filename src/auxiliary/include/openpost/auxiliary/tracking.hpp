#pragma once
// Tracking data for a ground station (manual Eqs. VII-14 to VII-24, figure VII-2): the station is
// fixed to the planet, on the reference ellipsoid by geodetic latitude, longitude and height; the
// slant-range vector r_SR runs from the station to the vehicle (Eq. VII-15).
//
// Departures from the manual (docs/auxiliary.md, "Tracking stations"):
//   - the station's position is the exact geodetic one (planet::r_E_from_geodetic), not Eq.
//     VII-14's (R_s + h_T) along the latitude's direction;
//   - "up" for the elevation and the azimuth's North-East plane is the station's ellipsoid normal
//     (its geodetic vertical), not the geocentric radius of Eq. VII-18: the two differ by the
//     geodetic-geocentric latitude difference, up to 0.19 deg on the Earth (at 45 deg latitude).
// Angles come from atan2 forms, so they stay accurate near 0, pi/2 and pi. A vehicle exactly at
// the station (r_SR = 0) gets fixed values: elevation pi/2, azimuth 0, cone 0, clock 0 and
// space losses -infinity; the visibility is pi/2 - mask.

#include <array>

#include "openpost/core/linear_algebra.hpp"
#include "openpost/planet/spheroid.hpp"

namespace openpost::auxiliary {

// The three link frequencies of the space losses, MHz (Eq. VII-24): command, telemetry, tracking.
inline constexpr std::array<double, 3> kDefaultLinkFrequencies_MHz{420.0, 2287.5, 5765.0};

// The international statute mile, exactly (Eq. VII-24's R_SLM is in statute miles).
inline constexpr double kStatuteMile_m = 1609.344;

struct TrackingStation {
  double geodetic_lat_rad = 0.0;
  double lon_rad = 0.0;    // east, planet-fixed
  double height_m = 0.0;   // above the ellipsoid, along its normal
  double elevation_mask_rad = 0.0;  // the station sees the vehicle above this elevation
};

// A station's planet-fixed position and local vertical, computed once per phase.
struct StationSite {
  Vec3 r_E_m = Vec3::Zero();     // Eq. VII-14, on the ellipsoid (exact geodetic)
  Mat3 C_TE = Mat3::Identity();  // planet-fixed to the station's North-East-Down frame T
  double elevation_mask_rad = 0.0;
  double height_m = 0.0;  // the station's height above the ellipsoid (TRKHTi)
};

// T is the topocentric frame of the geodetic vertical: x North, y East, z down the normal.
[[nodiscard]] StationSite make_station_site(const planet::Spheroid& shape, const TrackingStation& station);

struct TrackingLook {
  double slant_range_m = 0.0;  // r_SR, Eq. VII-16
  double elevation_rad = 0.0;  // above the station's geodetic horizon, [-pi/2, pi/2], Eq. VII-17
  double azimuth_rad = 0.0;    // clockwise from North, [0, 2 pi), Eq. VII-20
  double cone_rad = 0.0;       // of r_SR from the body x axis, [0, pi], Eq. VII-22
  double clock_rad = 0.0;      // atan2(y_SRB, z_SRB), from body z toward body y, (-pi, pi], Eq. VII-23
  double visibility_rad = 0.0;  // elevation - mask: positive while the station sees the vehicle
  std::array<double, 3> space_loss_dB{};  // Eq. VII-24, at each link frequency
};

// What `site` sees of the vehicle at r_I with body axes C_BI, at time t on a planet turning at
// omega_p (C_EI = math::make_C_EI(omega_p, t)), on the links of `frequencies_MHz`.
[[nodiscard]] TrackingLook track(const StationSite& site, const Vec3& r_I, const Mat3& C_BI, double time_s,
                                 double rotation_rate_rad_s, const std::array<double, 3>& frequencies_MHz);

// Free-space loss of Eq. VII-24: 36.56 + 20 log10(range in statute miles x frequency in MHz), dB.
// -infinity at zero range.
[[nodiscard]] double space_loss_dB(double slant_range_m, double frequency_MHz);

}  // namespace openpost::auxiliary
