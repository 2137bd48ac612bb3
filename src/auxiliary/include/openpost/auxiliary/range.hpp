#pragma once

// Downrange and crossrange over a reference great circle (manual p. VII-3, Eqs. VII-3 to VII-6):
// the reference passes through a point O (geocentric latitude phi*, longitude theta*) with
// heading A* (clockwise from North); the vehicle at P (phi_c, theta) is u along the circle and v
// normal to it. Signs as Eq. VII-3 gives them: u is positive ahead of O along A*, v positive to
// the LEFT of the heading (toward the circle's pole r_O x t_A*: north of an eastward circle).
// The circle is either fixed to the rotating planet (A* the planet-relative heading, Eq. VII-4)
// or inertially fixed, the planet turning under it (A* the inertial heading, Eq. VII-5).
// Distances are the angles times the mean of the surface radii below O and P (Eq. VII-6): the
// angles are exact on the sphere of directions; on the oblate planet the distance is the
// manual's approximation (geodesic.hpp gives the ellipsoid's shortest path).

#include <optional>

namespace openpost::auxiliary {

// How the reference circle moves (RNGREF).
enum class RangeReferenceFrame {
  planet_fixed,  // Eq. VII-4: theta'' = theta - theta*
  inertial,      // Eq. VII-5: theta'' = theta - theta* + omega_p (t - t*)
};

// Where and how the reference great circle is taken (RNGEVT, RNGREF, RNGAZ).
struct RangeReferenceSettings {
  double event_number = 1.0;  // RNGEVT: the event whose first occurrence takes it
  RangeReferenceFrame frame = RangeReferenceFrame::planet_fixed;
  std::optional<double> heading_rad;  // RNGAZ; else the vehicle's heading there
};

// The reference point and heading, taken at time t* (the initial state or an event).
struct GreatCircleReference {
  RangeReferenceFrame frame = RangeReferenceFrame::planet_fixed;
  double geocentric_lat_rad = 0.0;  // phi*
  double relative_lon_rad = 0.0;    // theta*, planet-relative at t*
  double heading_rad = 0.0;         // A*, clockwise from North
  double time_s = 0.0;              // t*
  double surface_radius_m = 0.0;    // R_s(phi*), for the mean radius of Eq. VII-6
};

struct GreatCircleRange {
  double downrange_angle_rad = 0.0;   // u, along the circle, in (-pi, pi]; the antipode of O is +pi
  double crossrange_angle_rad = 0.0;  // v, normal to it, in [-pi/2, pi/2], positive LEFT (Eq. VII-3)
  double downrange_m = 0.0;           // D_R = R_ave u  (Eq. VII-6)
  double crossrange_m = 0.0;          // C_R = R_ave v
};

// The range of the point at geocentric latitude phi_c, planet-relative longitude theta and
// surface radius R_s at time t, from `reference`, on a planet turning at omega_p (used only by the
// inertial circle). At the poles of the circle (v = +-90 deg) u is undefined; it is then whatever
// atan2 makes of the rounding residues (0 when they vanish exactly).
[[nodiscard]] GreatCircleRange great_circle_range(const GreatCircleReference& reference, double geocentric_lat_rad,
                                                  double relative_lon_rad, double surface_radius_m, double time_s,
                                                  double rotation_rate_rad_s);

}  // namespace openpost::auxiliary


