#include "openpost/planet/zonal_gravity.hpp"

#include <cmath>

namespace openpost::planet {

double potential_m2_s2(const PointMassField& field, const Vec3& r_I) {
  return field.mu_m3_s2 / r_I.norm();
}

Vec3 acceleration_I(const PointMassField& field, const Vec3& r_I) {
  const double r2 = r_I.squaredNorm();
  return (-field.mu_m3_s2 / (r2 * std::sqrt(r2))) * r_I;
}

double potential_m2_s2(const ZonalField& field, const Vec3& r_I) {
  // Eq. IV-2 with Z = z/r and R = RE/r:
  // U = MU/r [1 - J2/2 R^2 (3Z^2 - 1) - J3/2 R^3 (5Z^2 - 3) Z - J4/8 R^4 (35Z^4 - 30Z^2 + 3)]
  const double r = r_I.norm();
  const double zr = r_I.z() / r;
  const double z2 = zr * zr;
  const double rr = field.reference_radius_m / r;
  const double rr2 = rr * rr;
  return field.mu_m3_s2 / r *
         (1.0 - 0.5 * field.j2 * rr2 * (3.0 * z2 - 1.0) -
          0.5 * field.j3 * rr2 * rr * (5.0 * z2 - 3.0) * zr -
          0.125 * field.j4 * rr2 * rr2 * ((35.0 * z2 - 30.0) * z2 + 3.0));
}

Vec3 acceleration_I(const ZonalField& field, const Vec3& r_I) {
  const double r2 = r_I.squaredNorm();
  const double r = std::sqrt(r2);
  const double z = r_I.z();
  const double zr = z / r;  // Z of Eq. IV-4
  const double z2 = zr * zr;
  const double rr = field.reference_radius_m / r;  // R of Eq. IV-4
  const double rr2 = rr * rr;
  const double rr3 = rr2 * rr;
  const double rr4 = rr2 * rr2;
  const double mu_r3 = field.mu_m3_s2 / (r2 * r);
  const double j = 1.5 * field.j2;          // Eq. IV-4
  const double h = 2.5 * field.j3;          // Eq. IV-4
  const double d = -35.0 / 8.0 * field.j4;  // Eq. IV-4
  // Eq. IV-4: P = 1 + J R^2 (1 - 5Z^2) + H (R^3/r) (3 - 7Z^2) z + D R^4 (9Z^4 - 6Z^2 + 3/7)
  const double p = 1.0 + j * rr2 * (1.0 - 5.0 * z2) + h * rr3 * (3.0 - 7.0 * z2) * zr +
                   d * rr4 * ((9.0 * z2 - 6.0) * z2 + 3.0 / 7.0);
  // Eq. IV-3: G_z = -MU/r^3 [(1 + J R^2 (3 - 5Z^2)) z + H (R^3/r) (6z^2 - 7z^2 Z^2 - 3/5 r^2)
  //                          + D R^4 (15/7 - 10Z^2 + 9Z^4) z],
  // with the H term written as H R^3 r (6Z^2 - 7Z^4 - 3/5).
  const double gz_bracket =
      (1.0 + j * rr2 * (3.0 - 5.0 * z2) + d * rr4 * (15.0 / 7.0 + (9.0 * z2 - 10.0) * z2)) * z +
      h * rr3 * r * ((6.0 - 7.0 * z2) * z2 - 0.6);
  return {-mu_r3 * r_I.x() * p, -mu_r3 * r_I.y() * p, -mu_r3 * gz_bracket};  // Eq. IV-3
}

}  // namespace openpost::planet
