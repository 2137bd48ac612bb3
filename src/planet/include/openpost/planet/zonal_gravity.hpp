#pragma once
// The gravitational fields of manual Section IV ("Gravitational Model"): a point mass and the
// zonal harmonics J2-J4 (Eqs. IV-2 to IV-4), evaluated in the inertial frame from r_I. A zonal
// field is symmetric about the spin axis, which I and E share, so no planet rotation enters.
//
// Sign convention: the potential U is positive (U = MU/r for a point mass) and the acceleration
// is its gradient, g_I = grad U.

#include "openpost/core/linear_algebra.hpp"

namespace openpost::planet {

struct PointMassField {
  double mu_m3_s2 = 0.0;
};

// The zonal field of Eq. IV-2: unnormalized harmonics referred to RE (0 for one not flown).
struct ZonalField {
  double mu_m3_s2 = 0.0;
  double reference_radius_m = 0.0;
  double j2 = 0.0;
  double j3 = 0.0;
  double j4 = 0.0;
};

// U = MU / r (m^2/s^2).
[[nodiscard]] double potential_m2_s2(const PointMassField& field, const Vec3& r_I);
// g_I = -MU r_I / r^3 (m/s^2).
[[nodiscard]] Vec3 acceleration_I(const PointMassField& field, const Vec3& r_I);

// U of Eq. IV-2 (m^2/s^2).
[[nodiscard]] double potential_m2_s2(const ZonalField& field, const Vec3& r_I);
// g_I of Eqs. IV-3 and IV-4 (m/s^2).
[[nodiscard]] Vec3 acceleration_I(const ZonalField& field, const Vec3& r_I);

}  // namespace openpost::planet
