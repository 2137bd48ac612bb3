#include "openpost/planet/geodetic.hpp"

#include <algorithm>
#include <cmath>

namespace openpost::planet {

namespace {

constexpr double sq(double x) { return x * x; }

}  // namespace

// H. Vermeille, "Computing geodetic coordinates from geocentric coordinates", J. Geodesy 78
// (2004) 94-95: the latitude of the normal through (rho, z) from the real root u of a quartic,
// solved in closed form. The rearrangements that keep full precision (the sign of the square root
// in the cube, u + v and k written without subtraction, w clamped at 0) follow C. F. F. Karney's
// GeographicLib, class Geocentric (MIT licence), which documents them. The height is measured
// to the foot of the normal (below), not by Vermeille's formula.
namespace {

GeodeticNormal vermeille_normal(const Spheroid& shape, double rho_m, double z_m) {
  const double a = shape.equatorial_radius_m();
  const double e2 = shape.eccentricity_squared();
  const double e2m = shape.axis_ratio_squared();
  if (e2 == 0.0) {  // a sphere: the normal is the radius (at the centre, any direction; x chosen)
    const double r = std::sqrt(sq(rho_m) + sq(z_m));
    return r > 0.0 ? GeodeticNormal{z_m / r, rho_m / r, r - a} : GeodeticNormal{0.0, 1.0, -a};
  }

  const double e4 = e2 * e2;
  const double inv_a = 1.0 / a;  // one division instead of two (and no loss of accuracy measured)
  const double p = sq(rho_m * inv_a);
  const double q = e2m * sq(z_m * inv_a);
  const double r = (p + q - e4) * (1.0 / 6.0);

  if (e4 * q == 0.0 && r <= 0.0) {
    // On the equatorial plane within the evolute (rho <= RE e^2, about 43 km for the Earth), the
    // centre included: the two nearest surface points are symmetric about the equator; the one
    // on the side of z's sign bit is returned. tan phi = sqrt((e^4 - p) / ((1 - e^2) p)).
    const double zz = std::sqrt((e4 - p) / e2m);
    const double xx = std::sqrt(p);
    const double hyp_xz = std::sqrt(sq(xx) + sq(zz));
    return {std::copysign(zz / hyp_xz, z_m), xx / hyp_xz, -a * e2m * hyp_xz / e2};
  }

  const double s_r3 = 0.25 * e4 * p * q;  // Vermeille's s times r^3: no division by r
  const double r2 = r * r;
  const double r3 = r * r2;
  const double disc = s_r3 * (2.0 * r3 + s_r3);
  double u = r;
  if (disc >= 0.0) {
    double t3 = r3 + s_r3;                     // (r t)^3; the root's sign is chosen to add to
    t3 += std::copysign(std::sqrt(disc), t3);  // |t3|, which avoids cancellation
    const double t = std::cbrt(t3);            // r t (zero only at the evolute's cusp on the axis)
    u += t + (t != 0.0 ? r2 / t : 0.0);
  } else {
    // Only inside the evolute, off the equatorial plane: the cubic has three real roots; this
    // takes the one that gives the nearest surface point without cancellation.
    const double ang = std::atan2(std::sqrt(-disc), -(s_r3 + r3));
    u += 2.0 * r * std::cos(ang / 3.0);
  }
  const double v = std::sqrt(sq(u) + e4 * q);
  const double uv = u < 0.0 ? e4 * q / (v - u) : u + v;  // u + v > 0, without cancellation
  const double w = std::max(0.0, e2 * (uv - q) / (2.0 * v));
  const double k = uv / (std::sqrt(uv + sq(w)) + w);
  // tan phi = (z / k) / (rho / (k + e^2)) = z (k + e^2) / (rho k), k > 0. Vermeille's height,
  // (1 - (1 - e^2)/k) |(d, z)|, loses about 3 eps |r| to the cancellation in its first factor;
  // the distance along the normal to the foot point, rho cos phi + z sin phi
  // - a sqrt(1 - e^2 sin^2 phi), with cos and sin taken from the same two numbers, is insensitive
  // to a small error in phi and keeps about 2 eps |r|.
  const double tan_num = z_m * (k + e2);
  const double tan_den = rho_m * k;
  const double hyp = std::sqrt(sq(tan_num) + sq(tan_den));
  const double sin_phi = tan_num / hyp;
  const double cos_phi = tan_den / hyp;
  return {sin_phi, cos_phi, rho_m * cos_phi + z_m * sin_phi - a * std::sqrt(1.0 - e2 * sq(sin_phi))};
}

// B. R. Bowring, "Transformation from spatial to geographical coordinates", Survey Review 23
// (1976) 323-327: fixed-point iteration on the reduced latitude beta, tan phi =
// (z + e'^2 b sin^3 beta) / (rho - e^2 a cos^3 beta), tan beta = (b/a) tan phi, from
// tan beta = a z / (b rho), written without trigonometric functions. Two iterations agree with
// the closed form to 4.4e-16 rad in latitude and to rounding (3.4 eps |r|) in height, from 10 km
// below the ground to 4e8 m (2e6 random points), at 31 ns against its 75 ns.
GeodeticNormal bowring_normal(const Spheroid& shape, double rho_m, double z_m) {
  const double a = shape.equatorial_radius_m();
  const double b = shape.polar_radius_m();
  const double e2 = shape.eccentricity_squared();
  const double ep2_b = e2 / shape.axis_ratio_squared() * b;  // e'^2 b
  const double e2_a = e2 * a;
  double tan_beta_num = a * z_m, tan_beta_den = b * rho_m;
  double tan_phi_num = 0.0, tan_phi_den = 1.0;
  for (int iteration = 0; iteration < 2; ++iteration) {
    const double inv = 1.0 / std::sqrt(sq(tan_beta_num) + sq(tan_beta_den));
    const double sin_beta = tan_beta_num * inv, cos_beta = tan_beta_den * inv;
    tan_phi_num = z_m + ep2_b * sin_beta * sin_beta * sin_beta;
    tan_phi_den = rho_m - e2_a * cos_beta * cos_beta * cos_beta;
    tan_beta_num = b * tan_phi_num;
    tan_beta_den = a * tan_phi_den;
  }
  const double inv = 1.0 / std::sqrt(sq(tan_phi_num) + sq(tan_phi_den));
  const double sin_phi = tan_phi_num * inv, cos_phi = tan_phi_den * inv;
  return {sin_phi, cos_phi, rho_m * cos_phi + z_m * sin_phi - a * std::sqrt(1.0 - e2 * sq(sin_phi))};
}

}  // namespace

GeodeticNormal geodetic_normal(const Spheroid& shape, double rho_m, double z_m) {
  // Bowring's iteration wherever a vehicle can be; the closed form deeper than half the
  // equatorial radius, where two iterations no longer converge to rounding (1.8e-14 rad at
  // 0.3 RE, 1.1e-10 rad at 0.1 RE; at 0.5 RE and beyond, within 3.3e-16 rad of the closed form).
  const double a = shape.equatorial_radius_m();
  if (shape.eccentricity_squared() == 0.0 || sq(rho_m) + sq(z_m) < 0.25 * a * a)
    return vermeille_normal(shape, rho_m, z_m);
  return bowring_normal(shape, rho_m, z_m);
}

double geodetic_height_m(const Spheroid& shape, double rho_m, double z_m) {
  // On a sphere the height is the distance from the centre less the radius: the normal's
  // direction (two divisions) is not needed.
  if (shape.eccentricity_squared() == 0.0) return std::sqrt(sq(rho_m) + sq(z_m)) - shape.equatorial_radius_m();
  return geodetic_normal(shape, rho_m, z_m).height_m;
}

LatitudeHeight geodetic_lat_height(const Spheroid& shape, double rho_m, double z_m) {
  const GeodeticNormal n = geodetic_normal(shape, rho_m, z_m);
  return {std::atan2(n.sin_lat, n.cos_lat), n.height_m};
}

GeodeticPosition geodetic_from_r_E(const Spheroid& shape, const Vec3& r_E) {
  const double rho = std::sqrt(sq(r_E.x()) + sq(r_E.y()));
  const LatitudeHeight lh = geodetic_lat_height(shape, rho, r_E.z());
  return {lh.lat_rad, std::atan2(r_E.y(), r_E.x()), lh.height_m};
}

Vec3 r_E_from_geodetic(const Spheroid& shape, const GeodeticPosition& position) {
  const double s = std::sin(position.lat_rad);
  const double c = std::cos(position.lat_rad);
  const double n = shape.equatorial_radius_m() /
                   std::sqrt(1.0 - shape.eccentricity_squared() * s * s);  // prime-vertical radius
  const double rho = (n + position.height_m) * c;
  return {rho * std::cos(position.lon_rad), rho * std::sin(position.lon_rad),
          (n * shape.axis_ratio_squared() + position.height_m) * s};
}

double manual_geodetic_lat_rad(const Spheroid& shape, double geocentric_lat_rad) {
  // Eq. IV-1, written with atan2 so that the poles map to themselves.
  return std::atan2(shape.k() * std::sin(geocentric_lat_rad), std::cos(geocentric_lat_rad));
}

double manual_geocentric_lat_rad(const Spheroid& shape, double geodetic_lat_rad) {
  // Eq. VI-4, written with atan2 so that the poles map to themselves.
  return std::atan2(std::sin(geodetic_lat_rad), shape.k() * std::cos(geodetic_lat_rad));
}

}  // namespace openpost::planet
