#pragma once
// The constants that define a planet (manual Section IV, "Oblate Spheroid"): a plain settings
// aggregate (STYLE.md P2) in SI units, filled in by the deck binder from PLANET and its overrides
// RE RP OMEGA MU J2 J3 J4, or built directly by tests. The presets are in presets.hpp; the
// source of every preset value is in docs/planet.md.

#include "openpost/core/diagnostic.hpp"

namespace openpost::planet {

struct PlanetConstants {
  double equatorial_radius_m = 0.0;  // RE, semi-major axis of the meridian ellipse
  double polar_radius_m = 0.0;       // RP, semi-minor axis (RP <= RE: oblate or round)
  double rotation_rate_rad_s = 0.0;  // OMEGA, about the inertial z axis (negative: retrograde)
  double mu_m3_s2 = 0.0;             // MU, gravitational parameter G*M
  double j2 = 0.0;                   // zonal harmonics J2, J3, J4 (unnormalized), referred
  double j3 = 0.0;                   //   to RE as the reference radius, Eq. IV-2
  double j4 = 0.0;
};

// Every problem with `planet`, all of them: a non-finite value, a radius or MU that is not
// positive, RP > RE (prolate bodies are not modelled). Empty when the planet can be flown.
[[nodiscard]] Diagnostics validate(const PlanetConstants& planet);

}  // namespace openpost::planet
