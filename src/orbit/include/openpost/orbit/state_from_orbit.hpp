#pragma once
// Initial position and velocity from orbital parameters (manual "Orbital parameters (h_p, h_a, i,
// Omega, omega_p, theta)", Eqs. VI-12 and VI-13): the inverse of conic_elements for closed orbits.
// The caller turns the deck's perigee and apogee altitudes into radii (r_p = h_p + R, r_a =
// h_a + R, VI-12) with the planet's radius; this domain does not know the planet.

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/linear_algebra.hpp"

namespace openpost::orbit {

struct OrbitSpec {
  double perigee_radius_m = 0.0;  // r_p > 0
  double apogee_radius_m = 0.0;   // r_a >= r_p (r_a = r_p: circular)
  double inclination_rad = 0.0;   // i in [0, pi]
  double lan_rad = 0.0;           // longitude of the ascending node Omega, from ECI x
  double arg_perigee_rad = 0.0;   // omega, from the node in the direction of motion
  double true_anomaly_rad = 0.0;  // theta, from perigee in the direction of motion
};

struct CartesianState {
  Vec3 r_I_m = Vec3::Zero();
  Vec3 v_I_m_s = Vec3::Zero();
};

// Every problem with `spec` and mu: ORBIT_MU_NOT_POSITIVE, ORBIT_ELEMENT_NOT_FINITE,
// ORBIT_PERIGEE_RADIUS_NOT_POSITIVE, ORBIT_APOGEE_BELOW_PERIGEE, ORBIT_INCLINATION_OUT_OF_RANGE.
[[nodiscard]] Diagnostics validate(const OrbitSpec& spec, double mu_m3_s2);

// r_I and V_I on the ellipse `spec` about a point mass mu (Eqs. VI-12, VI-13). Throws
// DiagnosticError with the first of validate()'s problems.
[[nodiscard]] CartesianState state_from_orbit(const OrbitSpec& spec, double mu_m3_s2);

}  // namespace openpost::orbit
