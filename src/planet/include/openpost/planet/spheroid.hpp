#pragma once
// The planet's shape: an oblate spheroid (manual Section IV, figure IV-1), the meridian section an
// ellipse with semi-axes RE (equator) and RP (pole), rotationally symmetric about the z axis of
// both the inertial (I) and the planet-fixed (E) frame. RE = RP is a sphere.

#include "openpost/planet/planet_constants.hpp"

namespace openpost::planet {

class Spheroid {
 public:
  // Throws DiagnosticError (the first of validate()'s radius messages) if a radius is not finite
  // and positive or RP > RE: settings are validated before models are built (STYLE.md P2).
  explicit Spheroid(const PlanetConstants& planet);

  [[nodiscard]] double equatorial_radius_m() const { return a_; }
  [[nodiscard]] double polar_radius_m() const { return b_; }
  [[nodiscard]] double flattening() const { return f_; }
  // First eccentricity squared, e^2 = 1 - (RP/RE)^2 = f (2 - f).
  [[nodiscard]] double eccentricity_squared() const { return e2_; }
  // (RP/RE)^2 = 1 - e^2.
  [[nodiscard]] double axis_ratio_squared() const { return e2m_; }
  // The manual's k = (RE/RP)^2, Eq. IV-1.
  [[nodiscard]] double k() const { return k_; }

  // R_s, the distance from the centre to the surface at geocentric latitude phi_c, Eq. IV-1:
  // R_s = RE (1 + (k - 1) sin^2 phi_c)^(-1/2). Exact: it is the polar equation of the ellipse.
  [[nodiscard]] double surface_radius_m(double geocentric_lat_rad) const;
  // The same from sin phi_c (= z / r for a point at r), which needs no trigonometry.
  [[nodiscard]] double surface_radius_from_sin_lat_m(double sin_geocentric_lat) const;

 private:
  double a_;
  double b_;
  double f_;
  double e2_;
  double e2m_;
  double k_;
};

}  // namespace openpost::planet
