#include "openpost/dynamics/initial_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include "openpost/core/constants.hpp"
#include "openpost/dynamics/initial_state_messages.hpp"
#include "openpost/math/frames.hpp"
#include "openpost/planet/geodetic.hpp"

namespace openpost::dynamics {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

constexpr double sq(double x) { return x * x; }

void require_finite(std::string_view name, double value) {
  if (!std::isfinite(value))
    throw DiagnosticError(make_diagnostic(messages::initial_value_not_finite, name, value));
}

// A latitude or a flight-path angle: finite and within [-90, 90] deg.
void require_quarter_turn(std::string_view name, double angle_rad) {
  require_finite(name, angle_rad);
  if (std::abs(angle_rad) > std::numbers::pi / 2)
    throw DiagnosticError(make_diagnostic(messages::initial_angle_out_of_range, name, angle_rad / kDegToRad));
}

struct PositionNames {
  std::string_view lat, height;
};

[[noreturn]] void throw_unreachable(const PositionNames& names, double lat_rad, double height_m, double limit_m) {
  throw DiagnosticError(make_diagnostic(messages::initial_height_unreachable, names.lat, lat_rad / kDegToRad,
                                        names.height, height_m, limit_m));
}

// GDLAT + ALTITO: the defining relation. Past h = -N (1 - e^2) the normal has crossed the
// equatorial plane, and the point's own normal is another.
Vec3 from_geodetic_altitude(const planet::Spheroid& shape, const PositionNames& names, double lat,
                            double lon_I, double h) {
  const double n = shape.equatorial_radius_m() / std::sqrt(1.0 - shape.eccentricity_squared() * sq(std::sin(lat)));
  const double limit = -n * shape.axis_ratio_squared();
  if (!(h > limit)) throw_unreachable(names, lat, h, limit);
  return planet::r_E_from_geodetic(shape, {lat, lon_I, h});
}

// GDLAT + GCRAD: on the normal through the foot point F = (N cos phi, N (1 - e^2) sin phi) of the
// meridian plane, |F + h n|^2 = h^2 + 2 B h + |F|^2 with B = RE sqrt(1 - e^2 sin^2 phi), which
// rises with h from the equatorial plane (h = -N (1 - e^2), |F + h n| = N e^2 |cos phi|) on.
// The larger root of |F + h n| = r, written without cancellation:
// h = (r - |F|)(r + |F|) / (B + sqrt(r^2 - q^2)), q = N e^2 |sin phi cos phi| (B^2 + q^2 = |F|^2).
Vec3 from_geodetic_radius(const planet::Spheroid& shape, const PositionNames& names, double lat,
                          double lon_I, double r) {
  const double a = shape.equatorial_radius_m();
  const double e2 = shape.eccentricity_squared();
  const double s = std::sin(lat), c = std::cos(lat);
  const double w2 = 1.0 - e2 * s * s;
  const double n = a / std::sqrt(w2);
  const double limit = n * e2 * std::abs(c);
  if (!(r > limit)) throw_unreachable(names, lat, r, limit);
  const double foot = std::sqrt(sq(n * c) + sq(n * shape.axis_ratio_squared() * s));
  const double q = n * e2 * std::abs(s * c);
  const double h = (r - foot) * (r + foot) / (a * std::sqrt(w2) + std::sqrt((r - q) * (r + q)));
  return planet::r_E_from_geodetic(shape, {lat, lon_I, h});
}

// GCLAT + ALTITO: along the ray at geocentric latitude phi_c the height h(r) is the signed
// distance to a convex body, so it is convex in r, rises from -RP at the centre with slope
// dh/dr = cos(phi_g - phi_c) > 0, and lies between r - RE and r - RP. Newton's method from the
// radial guess h + R_s(phi_c) then converges monotonically (after at most one overshoot); steps
// that leave the bracket [h + RP, h + RE] bisect it instead. The heights are evaluated by the
// function planet_position uses, so the root is the one the output gives back.
Vec3 from_geocentric_altitude(const planet::Spheroid& shape, const PositionNames& names, double lat,
                              double lon_I, double h) {
  const double b = shape.polar_radius_m();
  if (!(h > -b)) throw_unreachable(names, lat, h, -b);
  const double s = std::sin(lat), c = std::cos(lat);
  double lo = h + b, hi = h + shape.equatorial_radius_m();
  double r = std::clamp(h + shape.surface_radius_m(lat), lo, hi);
  // The computed height carries a rounding error of about eps (r + RE) (its terms are of those
  // sizes), so a step that small is noise: it is taken, evaluated, and the iteration stops; the
  // best iterate is kept. Measured over 1e6 random cases from the centre to 1e9 m: 3 evaluations
  // in most, at most 8 for points spread through the planet, at most 19 as they near the centre
  // (log-uniformly down to 1e-12 RP, where the slope vanishes); the bound only guards against a
  // cycle.
  const double noise = 2.0 * kEps * shape.equatorial_radius_m();
  double best_r = r, best_error = std::numeric_limits<double>::infinity();
  bool converged = false;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const planet::GeodeticNormal normal = planet::geodetic_normal(shape, r * c, r * s);
    const double error = normal.height_m - h;
    if (std::abs(error) < best_error) {
      best_error = std::abs(error);
      best_r = r;
    }
    if (converged || error == 0.0) break;
    (error < 0.0 ? lo : hi) = r;
    double next = r - error / (c * normal.cos_lat + s * normal.sin_lat);
    converged = std::abs(next - r) <= noise + 2.0 * kEps * r;
    if (!converged && !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    r = next;
  }
  return best_r * Vec3(c * std::cos(lon_I), c * std::sin(lon_I), s);
}

Vec3 from_planet_relative(const PlanetRelativePosition& p, const planet::Spheroid& shape, double rotation_rate_rad_s,
                          double time_s) {
  using P = PlanetRelativePosition;
  const bool geodetic = p.latitude_kind == P::Latitude::geodetic;
  const bool relative = p.longitude_kind == P::Longitude::relative;
  const bool altitude = p.height_kind == P::Height::altitude;
  const PositionNames names{geodetic ? "GDLAT" : "GCLAT", altitude ? "ALTITO" : "GCRAD"};
  require_quarter_turn(names.lat, p.lat_rad);
  require_finite(relative ? "LONG" : "LONGI", p.lon_rad);
  require_finite(names.height, p.height_m);

  const double lon_I = relative ? p.lon_rad + rotation_rate_rad_s * time_s : p.lon_rad;  // Eq. VI-4
  if (geodetic)
    return altitude ? from_geodetic_altitude(shape, names, p.lat_rad, lon_I, p.height_m)
                    : from_geodetic_radius(shape, names, p.lat_rad, lon_I, p.height_m);
  if (altitude) return from_geocentric_altitude(shape, names, p.lat_rad, lon_I, p.height_m);
  if (!(p.height_m > 0.0)) throw_unreachable(names, p.lat_rad, p.height_m, 0.0);
  const double c = std::cos(p.lat_rad);
  return p.height_m * Vec3(c * std::cos(lon_I), c * std::sin(lon_I), std::sin(p.lat_rad));  // Eq. VI-5
}

struct VelocityNames {
  std::string_view speed, flight_path, azimuth;
};

VelocityNames velocity_names(LocalHorizontalVelocity::Reference reference) {
  switch (reference) {
    case LocalHorizontalVelocity::Reference::inertial: return {"VELI", "GAMMAI", "AZVELI"};
    case LocalHorizontalVelocity::Reference::planet_relative: return {"VELR", "GAMMAR", "AZVELR"};
    case LocalHorizontalVelocity::Reference::atmosphere_relative: break;
  }
  return {"VELA", "GAMMAA", "AZVELA"};
}

}  // namespace

Vec3 initial_position_I(const PositionSpec& position, const planet::Spheroid& shape, double rotation_rate_rad_s,
                        double time_s) {
  if (const auto* inertial = std::get_if<InertialPosition>(&position)) {
    require_finite("XI", inertial->r_I_m.x());
    require_finite("YI", inertial->r_I_m.y());
    require_finite("ZI", inertial->r_I_m.z());
    return inertial->r_I_m;
  }
  return from_planet_relative(std::get<PlanetRelativePosition>(position), shape, rotation_rate_rad_s, time_s);
}

Vec3 initial_velocity_I(const VelocitySpec& velocity, const Vec3& r_I_m, double rotation_rate_rad_s,
                        const Vec3& wind_G_m_s) {
  if (const auto* inertial = std::get_if<InertialVelocity>(&velocity)) {
    require_finite("VXI", inertial->v_I_m_s.x());
    require_finite("VYI", inertial->v_I_m_s.y());
    require_finite("VZI", inertial->v_I_m_s.z());
    return inertial->v_I_m_s;
  }
  const auto& local = std::get<LocalHorizontalVelocity>(velocity);
  const VelocityNames names = velocity_names(local.reference);
  require_finite(names.speed, local.speed_m_s);
  if (local.speed_m_s < 0.0)
    throw DiagnosticError(make_diagnostic(messages::initial_speed_negative, names.speed, local.speed_m_s));
  require_quarter_turn(names.flight_path, local.flight_path_rad);
  require_finite(names.azimuth, local.azimuth_rad);

  const double cg = std::cos(local.flight_path_rad);
  const Vec3 v_G = local.speed_m_s * Vec3(cg * std::cos(local.azimuth_rad), cg * std::sin(local.azimuth_rad),
                                          -std::sin(local.flight_path_rad));  // Eqs. VI-6, VI-8, VI-10
  const Mat3 C_IG = math::make_C_GI(r_I_m).transpose();
  const Vec3 omega_x_r = Vec3(0.0, 0.0, rotation_rate_rad_s).cross(r_I_m);
  switch (local.reference) {
    case LocalHorizontalVelocity::Reference::inertial: return C_IG * v_G;                           // Eq. VI-7
    case LocalHorizontalVelocity::Reference::planet_relative: return C_IG * v_G + omega_x_r;        // Eq. VI-9
    case LocalHorizontalVelocity::Reference::atmosphere_relative: break;
  }
  return C_IG * (v_G + wind_G_m_s) + omega_x_r;  // Eqs. VI-10, VI-11
}

}  // namespace openpost::dynamics
