#include "openpost/planet/spheroid.hpp"

#include <cmath>

namespace openpost::planet {

namespace {

// The radius messages of validate(), without the gravity constants (MU, J2-J4): a shape needs
// only its radii.
const PlanetConstants& checked_radii(const PlanetConstants& planet) {
  PlanetConstants radii{.equatorial_radius_m = planet.equatorial_radius_m,
                        .polar_radius_m = planet.polar_radius_m,
                        .mu_m3_s2 = 1.0};
  const Diagnostics problems = validate(radii);
  if (problems.has_errors()) throw DiagnosticError(problems.items().front());
  return planet;
}

}  // namespace

Spheroid::Spheroid(const PlanetConstants& planet)
    : a_(checked_radii(planet).equatorial_radius_m),
      b_(planet.polar_radius_m),
      f_((a_ - b_) / a_),
      e2_(f_ * (2.0 - f_)),
      e2m_((b_ / a_) * (b_ / a_)),
      k_((a_ / b_) * (a_ / b_)) {}

double Spheroid::surface_radius_m(double geocentric_lat_rad) const {
  return surface_radius_from_sin_lat_m(std::sin(geocentric_lat_rad));
}

double Spheroid::surface_radius_from_sin_lat_m(double sin_geocentric_lat) const {
  if (k_ == 1.0) return a_;  // a sphere: what the formula gives, without its square root and division
  return a_ / std::sqrt(1.0 + (k_ - 1.0) * sin_geocentric_lat * sin_geocentric_lat);  // Eq. IV-1
}

}  // namespace openpost::planet
