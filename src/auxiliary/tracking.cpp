#include "openpost/auxiliary/tracking.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "openpost/math/angles.hpp"
#include "openpost/math/frames.hpp"
#include "openpost/planet/geodetic.hpp"

namespace openpost::auxiliary {

namespace {

using math::kTwoPi;

double norm_of(double a, double b) { return std::sqrt(a * a + b * b); }

using math::wrap_two_pi;

}  // namespace

StationSite make_station_site(const planet::Spheroid& shape, const TrackingStation& station) {
  StationSite site;
  // Eq. VII-14, exactly: (N + h) cos(phi) (cos(lon), sin(lon)), (N (1 - e^2) + h) sin(phi).
  site.r_E_m = planet::r_E_from_geodetic(
      shape, {.lat_rad = station.geodetic_lat_rad, .lon_rad = station.lon_rad, .height_m = station.height_m});
  const double sp = std::sin(station.geodetic_lat_rad), cp = std::cos(station.geodetic_lat_rad);
  const double sl = std::sin(station.lon_rad), cl = std::cos(station.lon_rad);
  // Rows: North, East and Down (minus the ellipsoid normal) in planet-fixed components.
  site.C_TE << -sp * cl, -sp * sl, cp,  //
      -sl, cl, 0.0,                     //
      -cp * cl, -cp * sl, -sp;
  site.elevation_mask_rad = station.elevation_mask_rad;
  site.height_m = station.height_m;
  return site;
}

double space_loss_dB(double slant_range_m, double frequency_MHz) {
  if (slant_range_m == 0.0) return -std::numeric_limits<double>::infinity();
  return 36.56 + 20.0 * std::log10(slant_range_m / kStatuteMile_m * frequency_MHz);  // Eq. VII-24
}

TrackingLook track(const StationSite& site, const Vec3& r_I, const Mat3& C_BI, double time_s,
                   double rotation_rate_rad_s, const std::array<double, 3>& frequencies_MHz) {
  const Mat3 C_EI = math::make_C_EI(rotation_rate_rad_s, time_s);
  const Vec3 r_SR_I = r_I - C_EI.transpose() * site.r_E_m;  // Eq. VII-15
  TrackingLook look;
  look.slant_range_m = r_SR_I.norm();  // Eq. VII-16
  if (look.slant_range_m == 0.0) {
    look.elevation_rad = 0.5 * std::numbers::pi;
  } else {
    // Eqs. VII-17 to VII-20 in the geodetic NED frame: sin(el) = -z_T / r_SR, tan(Az) = y_T / x_T.
    const Vec3 r_SR_T = site.C_TE * (C_EI * r_SR_I);
    look.elevation_rad = std::atan2(-r_SR_T.z(), norm_of(r_SR_T.x(), r_SR_T.y()));
    look.azimuth_rad = wrap_two_pi(std::atan2(r_SR_T.y(), r_SR_T.x()));
    // Eqs. VII-21 to VII-23: cos^-1(x_SRB / r_SR) as an atan2; the clock angle from body z.
    const Vec3 r_SR_B = C_BI * r_SR_I;
    look.cone_rad = std::atan2(norm_of(r_SR_B.y(), r_SR_B.z()), r_SR_B.x());
    look.clock_rad = std::atan2(r_SR_B.y(), r_SR_B.z());
    if (look.clock_rad == -std::numbers::pi) look.clock_rad = std::numbers::pi;  // (-pi, pi]
  }
  look.visibility_rad = look.elevation_rad - site.elevation_mask_rad;
  for (std::size_t i = 0; i < frequencies_MHz.size(); ++i)
    look.space_loss_dB[i] = space_loss_dB(look.slant_range_m, frequencies_MHz[i]);
  return look;
}

}  // namespace openpost::auxiliary
