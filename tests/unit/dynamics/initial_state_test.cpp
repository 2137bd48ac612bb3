// The initial-condition conversions (manual Eqs. VI-4 to VI-11): known states from the NESC
// check-cases and closed forms, round trips through the output definitions (planet_position(),
// Eqs. IV-1 and VII-7; flight-path angle and azimuth in the geographic frame), and the errors.

#include "openpost/dynamics/initial_state.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "openpost/atmosphere/wind.hpp"
#include "openpost/core/units.hpp"
#include "openpost/dynamics/initial_state_messages.hpp"
#include "openpost/math/frames.hpp"
#include "openpost/planet/geodetic.hpp"
#include "openpost/planet/planet_position.hpp"
#include "openpost/planet/presets.hpp"

namespace openpost::dynamics {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

using P = PlanetRelativePosition;
using Ref = LocalHorizontalVelocity::Reference;

P position(P::Latitude lat_kind, double lat_rad, P::Longitude lon_kind, double lon_rad, P::Height height_kind,
           double height_m) {
  return {lat_kind, lat_rad, lon_kind, lon_rad, height_kind, height_m};
}

// The difference of two angles, modulo 2 pi.
double angle_difference(double a, double b) { return std::remainder(a - b, 2.0 * kPi); }

// The message identifier of the DiagnosticError that `f` throws, or "" if it throws none.
std::string error_id(const std::function<void()>& f) {
  try {
    f();
  } catch (const DiagnosticError& e) {
    return e.diagnostic().id;
  }
  return "";
}

// The output definitions (VII-7) of a velocity v (any reference) at r_I: speed, flight-path angle
// gamma = sin^-1(u_r . u_v) and azimuth atan2(v_East, v_North), in G from the geocentric latitude
// and inertial longitude by the trigonometric make_C_GI (the conversion uses the trig-free one).
struct Direction {
  double speed_m_s, flight_path_rad, azimuth_rad;
  Vec3 u_G;  // the unit vector in G
};
Direction direction(const planet::Spheroid& shape, const Vec3& r_I, const Vec3& v_I) {
  const planet::PlanetPosition p = planet::planet_position(shape, 0.0, r_I, 0.0);
  const Vec3 v_G = math::make_C_GI(p.geocentric_lat_rad, p.inertial_lon_rad) * v_I;
  const double speed = v_I.norm();
  return {speed, std::asin(r_I.normalized().dot(v_I) / speed), std::atan2(v_G.y(), v_G.x()), v_G / speed};
}

Vec3 omega_I(double rotation_rate_rad_s) { return {0.0, 0.0, rotation_rate_rad_s}; }

// ---- known states

TEST(InitialState, NescAtRestOnTheEquator) {
  // refdata/nesc/README.md, the check-cases' start: WGS 84, geodetic latitude 0, longitude 0,
  // altitude 30 000 ft, at rest relative to the Earth at t = 0, is ECI position
  // (20955646.325459316, 0, 0) ft and velocity (0, 1528.1098290457676, 0) ft/s. On the equator
  // the four latitude/height combinations name the same point. Tolerance: 2 ulp of the radius
  // (the references have 17 digits) and 2 ulp of the speed.
  const planet::Spheroid wgs84(planet::kWgs84);
  const double omega = planet::kWgs84.rotation_rate_rad_s;
  const Vec3 r_expected(20955646.325459316 * kFoot_m, 0.0, 0.0);
  const Vec3 v_expected(0.0, 1528.1098290457676 * kFoot_m, 0.0);
  const double h = 30000.0 * kFoot_m;
  for (const P& spec : {position(P::Latitude::geodetic, 0.0, P::Longitude::relative, 0.0, P::Height::altitude, h),
                        position(P::Latitude::geocentric, 0.0, P::Longitude::inertial, 0.0, P::Height::altitude, h),
                        position(P::Latitude::geodetic, 0.0, P::Longitude::relative, 0.0, P::Height::radius,
                                 r_expected.x()),
                        position(P::Latitude::geocentric, 0.0, P::Longitude::inertial, 0.0, P::Height::radius,
                                 r_expected.x())}) {
    const Vec3 r_I = initial_position_I(spec, wgs84, omega, 0.0);
    EXPECT_LE((r_I - r_expected).norm(), 2 * kEps * r_expected.x());
    const Vec3 v_I = initial_velocity_I(LocalHorizontalVelocity{Ref::planet_relative, 0.0, 0.0, 0.0}, r_I, omega,
                                        Vec3::Zero());
    EXPECT_LE((v_I - v_expected).norm(), 2 * kEps * v_expected.y());
  }
}

TEST(InitialState, NescEarthRelativeVelocity) {
  // The same start at altitude 0 with the Earth-relative NED velocity (0, 1000, -1000) ft/s:
  // VELR = 1000 sqrt 2 ft/s, GAMMAR = 45 deg, AZVELR = 90 deg. ECI: r = (20925646.325459316, 0,
  // 0) ft, v = (1000, 2525.9221945457675, 0) ft/s. Tolerance on v: 4 ulp of its size (cos 45 deg
  // and sqrt 2 are rounded, and omega x r is added to the largest component).
  const planet::Spheroid wgs84(planet::kWgs84);
  const double omega = planet::kWgs84.rotation_rate_rad_s;
  const Vec3 r_I = initial_position_I(
      position(P::Latitude::geodetic, 0.0, P::Longitude::relative, 0.0, P::Height::altitude, 0.0), wgs84, omega, 0.0);
  const Vec3 r_expected(20925646.325459316 * kFoot_m, 0.0, 0.0);
  EXPECT_LE((r_I - r_expected).norm(), 2 * kEps * r_expected.x());
  const LocalHorizontalVelocity velr{Ref::planet_relative, 1000.0 * std::numbers::sqrt2 * kFoot_m, 45.0 * kDeg,
                                     90.0 * kDeg};
  const Vec3 v_I = initial_velocity_I(velr, r_I, omega, Vec3::Zero());
  const Vec3 v_expected = Vec3(1000.0, 2525.9221945457675, 0.0) * kFoot_m;
  EXPECT_LE((v_I - v_expected).norm(), 4 * kEps * v_expected.norm());
}

TEST(InitialState, LongitudesAndTime) {
  // Eq. VI-4: theta_I = theta + omega_p t. After t, LONG = -omega_p t is LONGI = 0, and a quarter
  // turn of the planet later LONG = 0 is at theta_I = 90 deg. Tolerance: the rounding of
  // omega_p t (about 1 rad) and of its sine and cosine, 4 ulp of the radius.
  const planet::Spheroid wgs84(planet::kWgs84);
  const double omega = planet::kWgs84.rotation_rate_rad_s;
  const double t = 1000.0;
  const double a = wgs84.equatorial_radius_m();
  const Vec3 relative = initial_position_I(
      position(P::Latitude::geodetic, 0.0, P::Longitude::relative, -omega * t, P::Height::altitude, 0.0), wgs84,
      omega, t);
  EXPECT_LE((relative - Vec3(a, 0.0, 0.0)).norm(), 4 * kEps * a);
  const double quarter_turn_s = (kPi / 2) / omega;
  const Vec3 turned = initial_position_I(
      position(P::Latitude::geocentric, 0.0, P::Longitude::relative, 0.0, P::Height::radius, a), wgs84, omega,
      quarter_turn_s);
  EXPECT_LE((turned - Vec3(0.0, a, 0.0)).norm(), 4 * kEps * a);
}

TEST(InitialState, GeocentricAltitudeZeroIsTheSurfaceRadius) {
  // GCLAT with ALTITO = 0 lies on the ellipse: r = R_s(phi_c), Eq. IV-1 (the ellipse's polar
  // equation, independent of the Newton solution). On the equator and at the poles the normal is
  // the radius, so r = RE + h and RP + h exactly in exact arithmetic. Tolerance: 4 ulp of r
  // (R_s and the root are each within about 2 ulp).
  const planet::Spheroid wgs84(planet::kWgs84);
  for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 7.5) {
    const Vec3 r_I = initial_position_I(
        position(P::Latitude::geocentric, lat_deg * kDeg, P::Longitude::inertial, 0.3, P::Height::altitude, 0.0),
        wgs84, 0.0, 0.0);
    const double rs = wgs84.surface_radius_m(lat_deg * kDeg);
    EXPECT_NEAR(r_I.norm(), rs, 4 * kEps * rs) << lat_deg;
  }
  for (const double h : {-1.0e6, -2.0e4, 0.0, 1.0e5, 3.6e7}) {
    const auto radius_at = [&](double lat_rad) {
      return initial_position_I(
                 position(P::Latitude::geocentric, lat_rad, P::Longitude::inertial, 0.0, P::Height::altitude, h),
                 wgs84, 0.0, 0.0)
          .norm();
    };
    const double r_equator = wgs84.equatorial_radius_m() + h, r_pole = wgs84.polar_radius_m() + h;
    EXPECT_NEAR(radius_at(0.0), r_equator, 4 * kEps * r_equator) << h;
    EXPECT_NEAR(radius_at(kPi / 2), r_pole, 4 * kEps * r_pole) << h;
    EXPECT_NEAR(radius_at(-kPi / 2), r_pole, 4 * kEps * r_pole) << h;
  }
}

TEST(InitialState, MixedCombinationsReproduceTheGeodeticPoint) {
  // A point built by the defining relation from (phi_g, theta, h), r_E_from_geodetic, has
  // geocentric latitude atan2(z, rho) and radius |r|. (GCLAT, ALTITO) and (GDLAT, GCRAD) made of
  // those give it back. Tolerance: 8 ulp of |r|: the inputs are rounded (about 1 ulp each in
  // the angle and the radius, each moving the point by about 1 ulp of |r|) and the solutions
  // are within a few ulp.
  for (const planet::PlanetConstants& constants : {planet::kWgs84, planet::kFisher1960}) {
    const planet::Spheroid shape(constants);
    for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 11.25) {
      for (const double h : {-5.0e4, 0.0, 9144.0, 4.0e5, 3.6e7}) {
        const double lon = 2.0;
        const Vec3 r = planet::r_E_from_geodetic(shape, {lat_deg * kDeg, lon, h});
        const double gclat = std::atan2(r.z(), std::hypot(r.x(), r.y()));
        const Vec3 from_gclat = initial_position_I(
            position(P::Latitude::geocentric, gclat, P::Longitude::inertial, lon, P::Height::altitude, h), shape,
            0.0, 0.0);
        const Vec3 from_gdlat = initial_position_I(
            position(P::Latitude::geodetic, lat_deg * kDeg, P::Longitude::inertial, lon, P::Height::radius, r.norm()),
            shape, 0.0, 0.0);
        EXPECT_LE((from_gclat - r).norm(), 8 * kEps * r.norm()) << lat_deg << " " << h;
        EXPECT_LE((from_gdlat - r).norm(), 8 * kEps * r.norm()) << lat_deg << " " << h;
      }
    }
  }
}

TEST(InitialState, OnTheSurfaceTheManualFormIsExact) {
  // Eq. VI-4's phi_c = tan^-1(tan phi_g / k) and r = R_s(phi_c) hold exactly for a surface point
  // (planet::r_I_from_manual_coordinates), so GDLAT with ALTITO = 0 is that point. Tolerance:
  // 4 ulp of the radius, the rounding of the two constructions.
  const planet::Spheroid fisher(planet::kFisher1960);
  const double omega = planet::kFisher1960.rotation_rate_rad_s;
  for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 5.0) {
    const Vec3 manual = planet::r_I_from_manual_coordinates(fisher, omega, lat_deg * kDeg, -1.0, 0.0, 600.0);
    const Vec3 exact = initial_position_I(
        position(P::Latitude::geodetic, lat_deg * kDeg, P::Longitude::relative, -1.0, P::Height::altitude, 0.0),
        fisher, omega, 600.0);
    EXPECT_LE((exact - manual).norm(), 4 * kEps * manual.norm()) << lat_deg;
  }
}

// ---- round trips through the output definitions

TEST(InitialState, PositionRoundTripsThroughPlanetPosition) {
  // Every latitude/longitude/height combination on a grid (poles, negative heights, longitudes
  // past +-180 deg, a retrograde planet), through planet_position(): the named latitude, longitude
  // and height come back. Tolerances, from the error budgets of the parts: geodetic latitude
  // within 4 eps rad (planet/geodetic.hpp: 1.1 eps for the inverse, plus the forward map's
  // rounding); geocentric latitude 2 eps rad (atan2 of the rounded components); longitude
  // 2 eps (pi + |theta| + |omega t|) rad (the rounding of theta + omega t, of atan2's result of
  // up to pi, of the difference); heights and radii 6 eps |r| (the inverse's 2.1 eps |r|, the
  // forward map's and the solution's rounding). Measured over 2e5 random points per combination
  // and planet: 1.5 eps, 1.0 eps, 0.64 eps (pi + ...) and 3.3 eps |r|.
  struct Planet {
    planet::PlanetConstants constants;
    double rotation_rate_rad_s;
  };
  const std::vector<Planet> planets{{planet::kWgs84, planet::kWgs84.rotation_rate_rad_s},
                                    {planet::kFisher1960, -planet::kFisher1960.rotation_rate_rad_s},
                                    {planet::kSphere, 0.0}};
  const std::vector<double> lats_deg{-90.0, -89.999, -60.0, -45.0, -0.001, 0.0, 1e-9, 30.0, 45.0, 89.9, 90.0};
  const std::vector<double> lons_deg{-200.0, -180.0, -90.0, 0.0, 45.0, 179.99, 180.0, 400.0};
  const std::vector<double> altitudes_m{-2.0e5, -5000.0, 0.0, 9144.0, 1.2e5, 3.6e7};
  const std::vector<double> radius_offsets_m{-2.0e5, -5000.0, 0.0, 1.0e5, 4.2e7};  // added to RP
  double worst_lat = 0.0, worst_lon = 0.0, worst_height = 0.0;  // in the tolerances' units
  for (const Planet& planet : planets) {
    const planet::Spheroid shape(planet.constants);
    for (const double t : {0.0, 5000.0}) {
      for (const P::Latitude lat_kind : {P::Latitude::geodetic, P::Latitude::geocentric}) {
        for (const P::Longitude lon_kind : {P::Longitude::relative, P::Longitude::inertial}) {
          for (const P::Height height_kind : {P::Height::altitude, P::Height::radius}) {
            const bool altitude = height_kind == P::Height::altitude;
            for (const double lat_deg : lats_deg) {
              for (const double lon_deg : lons_deg) {
                for (const double height : altitude ? altitudes_m : radius_offsets_m) {
                  const double value = altitude ? height : shape.polar_radius_m() + height;
                  const P spec = position(lat_kind, lat_deg * kDeg, lon_kind, lon_deg * kDeg, height_kind, value);
                  const Vec3 r_I = initial_position_I(spec, shape, planet.rotation_rate_rad_s, t);
                  const planet::PlanetPosition p =
                      planet::planet_position(shape, planet.rotation_rate_rad_s, r_I, t);
                  const double lat = lat_kind == P::Latitude::geodetic ? p.geodetic_lat_rad : p.geocentric_lat_rad;
                  const double lon = lon_kind == P::Longitude::relative ? p.relative_lon_rad : p.inertial_lon_rad;
                  const double h = altitude ? p.geodetic_height_m : p.radius_m;
                  const double lat_error = std::abs(lat - spec.lat_rad) /
                                           ((lat_kind == P::Latitude::geodetic ? 4 : 2) * kEps);
                  const double lon_error =
                      std::abs(angle_difference(lon, spec.lon_rad)) /
                      (2 * kEps * (kPi + std::abs(spec.lon_rad) + std::abs(planet.rotation_rate_rad_s * t)));
                  const double height_error = std::abs(h - value) / (6 * kEps * p.radius_m);
                  worst_lat = std::max(worst_lat, lat_error);
                  worst_lon = std::max(worst_lon, lon_error);
                  worst_height = std::max(worst_height, height_error);
                  EXPECT_LE(lat_error, 1.0) << spec.lat_rad << " " << lat;
                  EXPECT_LE(lon_error, 1.0) << spec.lon_rad << " " << lon;
                  EXPECT_LE(height_error, 1.0) << value << " " << h << " at " << lat_deg;
                }
              }
            }
          }
        }
      }
    }
  }
  RecordProperty("worst_lat_fraction_of_tolerance", std::to_string(worst_lat));
  RecordProperty("worst_lon_fraction_of_tolerance", std::to_string(worst_lon));
  RecordProperty("worst_height_fraction_of_tolerance", std::to_string(worst_height));
}

TEST(InitialState, DeepPointsRoundTripToTheirLimits) {
  // Near each combination's limit (initial_state.hpp) the point is still found and gives its
  // inputs back: 1 km short of -RP for GCLAT + ALTITO (near the centre), within the evolute on the
  // equator for GDLAT + GCRAD, 1 km short of -N (1 - e^2) for GDLAT + ALTITO. Tolerances: the
  // heights to 8 eps RE (errors here scale with the planet, not with the small |r|), the
  // latitudes to 1e-12 rad (the inverse is conditioned by RE / |r|, up to 6e3 here).
  const planet::Spheroid wgs84(planet::kWgs84);
  const double a = wgs84.equatorial_radius_m(), b = wgs84.polar_radius_m();
  const double e2 = wgs84.eccentricity_squared();
  for (const double lat_deg : {-90.0, -30.0, 0.0, 10.0, 60.0, 90.0}) {
    const double lat = lat_deg * kDeg;
    const Vec3 deep = initial_position_I(
        position(P::Latitude::geocentric, lat, P::Longitude::inertial, 1.0, P::Height::altitude, -b + 1000.0), wgs84,
        0.0, 0.0);
    const planet::PlanetPosition p = planet::planet_position(wgs84, 0.0, deep, 0.0);
    EXPECT_NEAR(p.geodetic_height_m, -b + 1000.0, 8 * kEps * a) << lat_deg;
    EXPECT_NEAR(p.geocentric_lat_rad, lat, 1e-12) << lat_deg;

    const double n = a / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
    const double h_limit = -n * wgs84.axis_ratio_squared();
    const Vec3 low = initial_position_I(
        position(P::Latitude::geodetic, lat, P::Longitude::inertial, 1.0, P::Height::altitude, h_limit + 1000.0),
        wgs84, 0.0, 0.0);
    const planet::PlanetPosition q = planet::planet_position(wgs84, 0.0, low, 0.0);
    EXPECT_NEAR(q.geodetic_height_m, h_limit + 1000.0, 8 * kEps * a) << lat_deg;
    EXPECT_NEAR(q.geodetic_lat_rad, lat, 1e-12) << lat_deg;
  }
  const double r_limit = a * e2;  // GDLAT = 0: the radius must exceed RE e^2 (42.7 km)
  const Vec3 inside = initial_position_I(
      position(P::Latitude::geodetic, 0.0, P::Longitude::inertial, 0.0, P::Height::radius, r_limit + 1000.0), wgs84,
      0.0, 0.0);
  EXPECT_NEAR(inside.norm(), r_limit + 1000.0, 8 * kEps * a);
  EXPECT_EQ(planet::planet_position(wgs84, 0.0, inside, 0.0).geodetic_lat_rad, 0.0);
}

TEST(InitialState, VelocityRoundTripsThroughTheOutputDefinitions) {
  // Every reference, on a grid of positions (the poles included), speeds, flight-path angles
  // (+-90 deg included) and azimuths (retrograde and past 360 deg), with a wind for the
  // atmosphere-relative option: speed, direction, gamma and azimuth come back from the output
  // definitions (v_rel = v_I - omega x r; v_air = v_rel - C_GI^T wind_G, Eq. IV-18).
  // Tolerances: the reference velocity is recovered by subtracting the rotation and the wind
  // again, so its error is a few ulp of the largest of |v_I|, |omega x r|, |wind|, called vmax
  // (the rounding of v_G, of the rotation to I, of the sum and the difference, of the norm):
  // speed to 6 eps vmax; the unit vector in G to 8 eps vmax / V. gamma = sin^-1(...) has the
  // condition number 1 / cos gamma, compared to 8 eps vmax / (V cos gamma) where |gamma| <= 89 deg
  // (at +-90 deg the unit vector says it all); the azimuth to 8 eps vmax / (V cos gamma) where
  // cos gamma >= 1e-3 (at +-90 deg it is arbitrary). Measured over 3e5 random cases: 3.0, 2.5,
  // 2.3 and 4.3 of those units.
  const planet::Spheroid wgs84(planet::kWgs84);
  const double omega = planet::kWgs84.rotation_rate_rad_s;
  const Vec3 wind_G(-12.0, 35.0, 2.5);
  std::vector<Vec3> points;
  for (const double lat_deg : {-90.0, -45.0, 0.0, 28.5, 90.0})
    for (const double lon_deg : {-120.0, 0.0, 170.0})
      points.push_back(initial_position_I(
          position(P::Latitude::geodetic, lat_deg * kDeg, P::Longitude::inertial, lon_deg * kDeg, P::Height::altitude,
                   1.0e5),
          wgs84, omega, 0.0));
  const std::vector<double> gammas_deg{-90.0, -89.999, -45.0, -1e-3, 0.0, 30.0, 89.0, 89.999, 90.0};
  const std::vector<double> azimuths_deg{-180.0, -135.0, -90.0, 0.0, 45.0, 90.0, 180.0, 270.0, 400.0};
  for (const Vec3& r_I : points) {
    for (const Ref reference : {Ref::inertial, Ref::planet_relative, Ref::atmosphere_relative}) {
      for (const double speed : {1.0, 300.0, 7800.0}) {
        for (const double gamma_deg : gammas_deg) {
          for (const double az_deg : azimuths_deg) {
            const LocalHorizontalVelocity spec{reference, speed, gamma_deg * kDeg, az_deg * kDeg};
            const Vec3 v_I = initial_velocity_I(spec, r_I, omega, wind_G);
            const Mat3 C_GI = math::make_C_GI(r_I);
            Vec3 v = v_I;
            if (reference != Ref::inertial) v -= omega_I(omega).cross(r_I);
            if (reference == Ref::atmosphere_relative)
              v = atmosphere::air_relative_velocity_I(v_I, r_I, omega_I(omega), atmosphere::wind_I(wind_G, C_GI));
            const Direction d = direction(wgs84, r_I, v);
            const double vmax = std::max({v_I.norm(), omega * r_I.norm(), wind_G.norm()});
            const double cg = std::cos(spec.flight_path_rad);
            const Vec3 u_expected(cg * std::cos(spec.azimuth_rad), cg * std::sin(spec.azimuth_rad),
                                  -std::sin(spec.flight_path_rad));
            EXPECT_NEAR(d.speed_m_s, speed, 6 * kEps * vmax);
            EXPECT_LE((d.u_G - u_expected).norm(), 8 * kEps * vmax / speed) << gamma_deg << " " << az_deg;
            if (std::abs(gamma_deg) <= 89.0) {
              EXPECT_NEAR(d.flight_path_rad, spec.flight_path_rad, 8 * kEps * vmax / (speed * cg)) << gamma_deg;
            }
            if (cg >= 1e-3) {
              EXPECT_LE(std::abs(angle_difference(d.azimuth_rad, spec.azimuth_rad)), 8 * kEps * vmax / (speed * cg))
                  << az_deg << " at gamma " << gamma_deg;
            }
          }
        }
      }
    }
  }
}

TEST(InitialState, AtmosphereRelativeVelocityWithAWind) {
  // Closed form at (0, 0) on the WGS 84 equator at t = 0, where G's North, East and Down are
  // +z_I, +y_I and -x_I: VELA = 100 m/s due East, level, in a wind of (3, 20, -1) m/s NED (an
  // updraft of 1 m/s) is v_I = (1, 120 + omega RE, 3) m/s (Eqs. VI-10, VI-11). The wind does not
  // enter the other options. Tolerance: 2 ulp of |v_I|.
  const planet::Spheroid wgs84(planet::kWgs84);
  const double omega = planet::kWgs84.rotation_rate_rad_s;
  const double a = wgs84.equatorial_radius_m();
  const Vec3 r_I(a, 0.0, 0.0);
  const Vec3 wind_G(3.0, 20.0, -1.0);
  const Vec3 v_I =
      initial_velocity_I(LocalHorizontalVelocity{Ref::atmosphere_relative, 100.0, 0.0, kPi / 2}, r_I, omega, wind_G);
  const Vec3 v_expected(1.0, 120.0 + omega * a, 3.0);
  EXPECT_LE((v_I - v_expected).norm(), 2 * kEps * v_expected.norm());
  for (const Ref reference : {Ref::inertial, Ref::planet_relative}) {
    const LocalHorizontalVelocity spec{reference, 100.0, 0.1, 0.2};
    EXPECT_EQ(initial_velocity_I(spec, r_I, omega, wind_G), initial_velocity_I(spec, r_I, omega, Vec3::Zero()));
  }
}

TEST(InitialState, InertialOptionsAreTakenAsGiven) {
  // XI YI ZI and VXI VYI VZI need no transformation (manual, "Initialization").
  const planet::Spheroid wgs84(planet::kWgs84);
  const Vec3 r(7.0e6, -1.0e6, 2.0e5), v(-100.0, 7500.0, 20.0);
  EXPECT_EQ(initial_position_I(InertialPosition{r}, wgs84, 7.3e-5, 100.0), r);
  EXPECT_EQ(initial_velocity_I(InertialVelocity{v}, r, 7.3e-5, Vec3(1.0, 2.0, 3.0)), v);
}

// ---- errors

TEST(InitialState, InvalidInputsAreDiagnosed) {
  const planet::Spheroid wgs84(planet::kWgs84);
  const double a = wgs84.equatorial_radius_m(), b = wgs84.polar_radius_m();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto pos = [&](const PositionSpec& spec) {
    return [&wgs84, spec] { (void)initial_position_I(spec, wgs84, 7.3e-5, 0.0); };
  };
  const auto vel = [](const VelocitySpec& spec) {
    return [spec] { (void)initial_velocity_I(spec, Vec3(7.0e6, 0.0, 0.0), 7.3e-5, Vec3::Zero()); };
  };
  const std::string not_finite(messages::initial_value_not_finite.id);
  const std::string angle(messages::initial_angle_out_of_range.id);
  const std::string unreachable(messages::initial_height_unreachable.id);
  const std::string negative(messages::initial_speed_negative.id);
  using L = P::Latitude;
  using G = P::Longitude;
  using H = P::Height;

  EXPECT_EQ(error_id(pos(InertialPosition{Vec3(1.0, nan, 0.0)})), not_finite);
  EXPECT_EQ(error_id(pos(position(L::geodetic, nan, G::relative, 0.0, H::altitude, 0.0))), not_finite);
  EXPECT_EQ(error_id(pos(position(L::geodetic, 0.0, G::inertial, inf, H::altitude, 0.0))), not_finite);
  EXPECT_EQ(error_id(pos(position(L::geocentric, 0.0, G::relative, 0.0, H::radius, inf))), not_finite);
  EXPECT_EQ(error_id(pos(position(L::geodetic, 90.001 * kDeg, G::relative, 0.0, H::altitude, 0.0))), angle);
  EXPECT_EQ(error_id(pos(position(L::geocentric, -kPi, G::relative, 0.0, H::altitude, 0.0))), angle);
  EXPECT_EQ(error_id(pos(position(L::geodetic, -90.0 * kDeg, G::relative, 0.0, H::altitude, 0.0))), "");

  // The limits of initial_state.hpp, just past and just short of them.
  EXPECT_EQ(error_id(pos(position(L::geocentric, 0.3, G::relative, 0.0, H::altitude, -b))), unreachable);
  EXPECT_EQ(error_id(pos(position(L::geocentric, 0.3, G::relative, 0.0, H::altitude, -b + 1.0))), "");
  EXPECT_EQ(error_id(pos(position(L::geocentric, 0.3, G::relative, 0.0, H::radius, 0.0))), unreachable);
  EXPECT_EQ(error_id(pos(position(L::geocentric, 0.3, G::relative, 0.0, H::radius, -1.0))), unreachable);
  const double e2 = wgs84.eccentricity_squared();
  EXPECT_EQ(error_id(pos(position(L::geodetic, 0.0, G::relative, 0.0, H::radius, a * e2))), unreachable);
  EXPECT_EQ(error_id(pos(position(L::geodetic, 0.0, G::relative, 0.0, H::radius, a * e2 + 1.0))), "");
  EXPECT_EQ(error_id(pos(position(L::geodetic, 0.0, G::relative, 0.0, H::altitude, -a * (1 - e2)))), unreachable);
  EXPECT_EQ(error_id(pos(position(L::geodetic, 0.0, G::relative, 0.0, H::altitude, -a * (1 - e2) + 1.0))), "");
  EXPECT_EQ(error_id(pos(position(L::geodetic, kPi / 2, G::relative, 0.0, H::altitude, -b))), unreachable);

  EXPECT_EQ(error_id(vel(InertialVelocity{Vec3(0.0, 0.0, inf)})), not_finite);
  EXPECT_EQ(error_id(vel(LocalHorizontalVelocity{Ref::planet_relative, -1.0, 0.0, 0.0})), negative);
  EXPECT_EQ(error_id(vel(LocalHorizontalVelocity{Ref::inertial, nan, 0.0, 0.0})), not_finite);
  EXPECT_EQ(error_id(vel(LocalHorizontalVelocity{Ref::atmosphere_relative, 1.0, 91.0 * kDeg, 0.0})), angle);
  EXPECT_EQ(error_id(vel(LocalHorizontalVelocity{Ref::atmosphere_relative, 1.0, 0.0, inf})), not_finite);
}

TEST(InitialState, MessagesNameTheInputAndTheLimit) {
  // The text names the POST variables and the limit, in the catalog's units.
  const planet::Spheroid wgs84(planet::kWgs84);
  try {
    (void)initial_position_I(position(P::Latitude::geocentric, 30.0 * kDeg, P::Longitude::relative, 0.0,
                                      P::Height::altitude, -7.0e6),
                             wgs84, 0.0, 0.0);
    ADD_FAILURE() << "no error";
  } catch (const DiagnosticError& e) {
    EXPECT_EQ(e.diagnostic().message,
              "no point at GCLAT = 30 deg has ALTITO = -7000000 m: it must exceed "
              "-6356752.314245179 m at that latitude");
  }
  try {
    (void)initial_velocity_I(LocalHorizontalVelocity{Ref::atmosphere_relative, -2.0, 0.0, 0.0}, Vec3(7e6, 0, 0), 0.0,
                             Vec3::Zero());
    ADD_FAILURE() << "no error";
  } catch (const DiagnosticError& e) {
    EXPECT_EQ(e.diagnostic().message, "initial speed VELA = -2 m/s is negative");
  }
}

TEST(InitialState, MessageIdentifiersAreUnique) {
  const auto& all = messages::initial_state_messages;
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) EXPECT_NE(all[i].id, all[j].id);
}

}  // namespace
}  // namespace openpost::dynamics
