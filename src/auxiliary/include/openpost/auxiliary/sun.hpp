#pragma once
// Sun and shadow (manual Eqs. VII-31 to VII-36): the vernal-equinox (mean equator and equinox of
// 1950, frame M) position and velocity, the Sun direction, its cone and clock angles in body axes,
// and the cylindrical shadow function. The Sun is fixed in inertial space over a simulation, as in
// POST.
//
// Angle conventions are the almanac's (docs/auxiliary.md): hour angles are measured westward from
// the Greenwich meridian, so the right ascension of Greenwich is GHA and the Sun's is GHA - GHAS
// (the manual's VII-33 prints GHA + GHAS). All three inputs hold at trajectory time t = 0, when
// x_I is Greenwich, so C_MI is constant and POST's TRPM is not needed.

#include "openpost/core/linear_algebra.hpp"

namespace openpost::auxiliary {

// The inputs of the sun-shadow calculations, at the trajectory's time 0.
struct SunSettings {
  double greenwich_hour_angle_rad = 0.0;      // GHA of the 1950 mean equinox (= RA of Greenwich)
  double sun_greenwich_hour_angle_rad = 0.0;  // GHAS, the Sun's Greenwich hour angle
  double sun_declination_rad = 0.0;           // DECS
};

struct SunGeometry {
  Mat3 C_MI = Mat3::Identity();  // [IV] (Eq. III-12): math::make_C_MI(-GHA); r_M = C_MI r_I
  Vec3 u_sun_M = Vec3::UnitX();  // Eq. VII-33: RA GHA - GHAS, declination DECS
  Vec3 u_sun_I = Vec3::UnitX();  // C_MI^T u_sun_M: longitude -GHAS, latitude DECS at t = 0
  double greenwich_ra_rad = 0.0;  // GHA: the right ascension of Greenwich at t = 0 (RASGM there)
};

// Eqs. VII-31 to VII-33: the M-frame rotation and the Sun's unit vector in M and I.
[[nodiscard]] SunGeometry make_sun_geometry(const SunSettings& settings);

struct SunAngles {
  double cone_rad = 0.0;   // cos^-1(x_B . u_sun) in [0, pi], Eq. VII-34 (as an atan2)
  double clock_rad = 0.0;  // atan2(y_sB, z_sB) in [-pi, pi], from z_B towards y_B, Eq. VII-34
};

// The Sun's cone and clock angles in the body frame of C_BI, u_sB = C_BI u_sun_I (Eq. VII-35).
[[nodiscard]] SunAngles sun_angles(const SunGeometry& sun, const Mat3& C_BI);

struct Shadow {
  double perpendicular_m = 0.0;  // A = |r - (r . u_sun) u_sun|, POST's AR
  double function_m = 0.0;       // S, Eq. VII-36: < 0 in the shadow, >= 0 in sunlight
};

// The cylindrical shadow of a planet of mean radius (RE + RP)/2 = shadow_radius_m: S = A - R
// behind the planet (r . u_sun < 0) and A + R (always > 0) on the day side, so that S changes sign
// only on the shadow cylinder; the vehicle enters the shadow as S decreases through 0.
[[nodiscard]] Shadow shadow(const SunGeometry& sun, const Vec3& r_I, double shadow_radius_m);

}  // namespace openpost::auxiliary
