#pragma once
// Direction-cosine matrices between the frames of manual Section III ("Transformations").
//
// Naming (docs/conventions.md): C_XY maps components in frame Y to components in frame X,
// v_X = C_XY * v_Y, so C_BI = C_BG * C_GI composes by matching letters. POST writes the same
// matrices as [YX]: its [IB] is our C_BI, its [LB] our C_BL. Frame letters:
//   I  planet-centred inertial (x through Greenwich at t = 0, z along the spin axis)
//   E  planet-centred rotating, Earth-fixed (POST's "P", planet relative)
//   L  inertial launch frame (x up the launch vertical, z along the launch azimuth)
//   G  geographic (x North, y East, z down, at the geocentric latitude and longitude)
//   A  atmosphere-relative velocity system (POST's ARVS)
//   B  body (x forward, y right, z down)
//   R  body reference (x aft, y right, z up: the trim-geometry frame)
//   M  mean equator and equinox of 1950 (POST's "VE", vernal equinox)

#include "openpost/core/linear_algebra.hpp"
#include "openpost/math/attitude.hpp"

namespace openpost::math {

// The elementary (passive) rotation by angle_rad about a coordinate axis: the DCM from a frame to
// the frame turned by angle_rad about that axis. Every matrix below is a product of these.
[[nodiscard]] Mat3 elementary_rotation(Axis axis, double angle_rad);

// The same from the angle's cosine and sine.
[[nodiscard]] Mat3 elementary_rotation(Axis axis, CosSin angle);

// [IL], Eq. III-2: inertial to launch, from the launch latitude phi_L, inertial longitude theta_L
// and azimuth Az_L. x_L is along the radius at (phi_L, theta_L); z_L is horizontal along Az_L.
[[nodiscard]] Mat3 make_C_LI(double launch_lat_rad, double launch_inertial_lon_rad,
                             double launch_azimuth_rad);

// [LB], Eq. III-5: launch to body, from the inertial Euler angles (roll, yaw, pitch).
[[nodiscard]] Mat3 make_C_BL(const InertialEulerAngles& angles);
[[nodiscard]] Mat3 make_C_BL(CosSin roll, CosSin yaw, CosSin pitch);  // from their cosines and sines

// [IG], Eq. III-6: inertial to geographic, from the geocentric latitude and inertial longitude.
[[nodiscard]] Mat3 make_C_GI(double geocentric_lat_rad, double inertial_lon_rad);

// The same from the inertial position itself, without trigonometric functions (sin and cos of the
// latitude and longitude are ratios of the position's components); over a pole, longitude 0.
[[nodiscard]] Mat3 make_C_GI(const Vec3& r_I);

// The same when the distance from the spin axis sqrt(x^2 + y^2) and the radius |r_I| are known.
[[nodiscard]] Mat3 make_C_GI(const Vec3& r_I, double equatorial_distance_m, double radius_m);

// [GB], Eq. III-7: geographic to body, from the relative Euler angles (yaw, pitch, roll).
[[nodiscard]] Mat3 make_C_BG(const RelativeEulerAngles& angles);
[[nodiscard]] Mat3 make_C_BG(CosSin yaw, CosSin pitch, CosSin roll);  // from their cosines and sines

// [GA], Eq. III-8: geographic to atmosphere-relative velocity system, from the relative flight
// azimuth Az_A (clockwise from North) and flight-path angle gamma_A (positive up).
[[nodiscard]] Mat3 make_C_AG(double azimuth_rad, double flight_path_angle_rad);

// [AB], Eq. III-9: velocity system to body, from the aerodynamic angles (bank, sideslip, attack).
[[nodiscard]] Mat3 make_C_BA(const AerodynamicAngles& angles);
[[nodiscard]] Mat3 make_C_BA(CosSin bank, CosSin sideslip, CosSin attack);  // from their cosines and sines

// [IP], Eq. III-10: inertial to planet-fixed after the planet has turned omega_p * t.
[[nodiscard]] Mat3 make_C_EI(double planet_rate_rad_s, double time_s);

// [RB], Eq. III-11: body reference to body (constant, its own inverse).
[[nodiscard]] Mat3 make_C_BR();

// [IV], Eq. III-12: inertial to the 1950 mean equator and equinox frame, the passive rotation by
// theta about the common z axis: x_I lands at right ascension -theta in M. The manual prints
// theta = GHA + omega_p (t - t_ref); with the almanac's GHA (westward from Greenwich, so the right
// ascension of Greenwich, x_I at t = 0) the matrix is make_C_MI(-GHA), constant because the
// inertial frame does not turn (auxiliary::make_sun_geometry, docs/auxiliary.md). The caller
// forms theta.
[[nodiscard]] Mat3 make_C_MI(double theta_rad);

}  // namespace openpost::math
