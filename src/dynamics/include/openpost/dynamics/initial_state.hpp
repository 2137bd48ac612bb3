#pragma once
// The initial inertial position and velocity from the deck's initialization options (manual
// Section VI, "Initialization", Eqs. VI-4 to VI-11): two options for the position, five for the
// velocity, less the orbital-parameters option (Eqs. VI-12, VI-13), which is in the orbit domain.
//
// Each conversion is the exact inverse of the output definitions (Eqs. IV-1, VII-7, as
// planet::planet_position() computes them): GDLAT is the exact geodetic latitude, ALTITO the
// height along the ellipsoid normal, GCLAT the geocentric latitude, GCRAD the radius, LONG the
// planet-relative and LONGI the inertial longitude; the flight-path angle is
// gamma = sin^-1(u_r . u_v), positive up, and the azimuth atan2(v_East, v_North), clockwise from
// North, both in POST's geographic frame G (North, East, Down at the geocentric latitude). A
// round trip through those definitions gives the inputs back to rounding (angles modulo 2 pi; at
// gamma = +-90 deg the azimuth is arbitrary). Where the manual approximates (Eq. VI-4's
// phi_c = tan^-1(tan phi_g / k), r = h + R_s(phi_c)), this does not: see
// planet::r_I_from_manual_coordinates for the manual's form.
//
// Invalid inputs throw DiagnosticError (initial_state_messages.hpp): a value that is not finite,
// a latitude or flight-path angle outside [-90, 90] deg, a negative speed, and a height or radius
// that no point at the given latitude has (the limits are on initial_position_I).

#include <variant>

#include "openpost/core/linear_algebra.hpp"
#include "openpost/planet/spheroid.hpp"

namespace openpost::dynamics {

// XI, YI, ZI: the inertial position components, taken as they are.
struct InertialPosition {
  Vec3 r_I_m = Vec3::Zero();
};

// Eqs. VI-4, VI-5: a latitude (GDLAT or GCLAT), a longitude (LONG or LONGI) and a height (ALTITO
// or GCRAD), any of the eight combinations.
struct PlanetRelativePosition {
  enum class Latitude { geodetic, geocentric };  // GDLAT, GCLAT
  enum class Longitude { relative, inertial };   // LONG (theta_I = theta + omega_p t), LONGI
  enum class Height { altitude, radius };        // ALTITO (along the normal), GCRAD

  Latitude latitude_kind = Latitude::geodetic;
  double lat_rad = 0.0;  // [-pi/2, pi/2]
  Longitude longitude_kind = Longitude::relative;
  double lon_rad = 0.0;  // east, any finite value
  Height height_kind = Height::altitude;
  double height_m = 0.0;  // the altitude or the radius
};

using PositionSpec = std::variant<InertialPosition, PlanetRelativePosition>;

// VXI, VYI, VZI: the inertial velocity components, taken as they are.
struct InertialVelocity {
  Vec3 v_I_m_s = Vec3::Zero();
};

// Eqs. VI-6 to VI-11: speed, flight-path angle and azimuth of the inertial (VELI, GAMMAI,
// AZVELI), planet-relative (VELR, GAMMAR, AZVELR) or atmosphere-relative (VELA, GAMMAA, AZVELA)
// velocity.
struct LocalHorizontalVelocity {
  enum class Reference { inertial, planet_relative, atmosphere_relative };

  Reference reference = Reference::inertial;
  double speed_m_s = 0.0;        // >= 0
  double flight_path_rad = 0.0;  // [-pi/2, pi/2], positive up
  double azimuth_rad = 0.0;      // clockwise from North, any finite value
};

using VelocitySpec = std::variant<InertialVelocity, LocalHorizontalVelocity>;

// The inertial position at time t of the planet's rotation (omega_p t since x_E passed x_I).
// The combinations with a solution only in part of space, and their limits:
//   GDLAT + ALTITO  h > -N (1 - e^2), N = RE / sqrt(1 - e^2 sin^2 phi_g): the point must stay on
//                   the latitude's side of the equatorial plane, about 6357 km below the ground
//                   (exact: the defining relation, planet::r_E_from_geodetic);
//   GDLAT + GCRAD   r > N e^2 |cos phi_g|, the same limit as a radius (under 43 km for the
//                   Earth); exact, the larger root of a quadratic in the height;
//   GCLAT + ALTITO  h > -RP: the height along a ray from the centre rises monotonically from
//                   -RP at the centre; solved for the radius by Newton's method safeguarded
//                   by bisection in the bracket h + RP <= r <= h + RE, to rounding;
//   GCLAT + GCRAD   r > 0.
[[nodiscard]] Vec3 initial_position_I(const PositionSpec& position, const planet::Spheroid& shape,
                                      double rotation_rate_rad_s, double time_s);

// The inertial velocity at r_I (Eqs. VI-7, VI-9, VI-11): v_I = C_GI^T v_G, plus omega_p x r_I for
// the planet-relative velocity, plus omega_p x r_I + C_GI^T wind_G for the atmosphere-relative
// one (wind_G is the wind at r_I relative to the planet, Eq. IV-18; the other options ignore it).
// Over a pole G is taken at longitude 0, as make_C_GI(r_I) does.
[[nodiscard]] Vec3 initial_velocity_I(const VelocitySpec& velocity, const Vec3& r_I_m,
                                      double rotation_rate_rad_s, const Vec3& wind_G_m_s);

}  // namespace openpost::dynamics
