// Winds (Eq. IV-16 to IV-19) and the atmosphere-relative velocity. Expected values are the
// geometry of the set-ups: east at latitude 0, longitude 0 is inertial +y at t = 0, and so on.

#include "openpost/atmosphere/wind.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "openpost/atmosphere/messages.hpp"
#include "openpost/core/constants.hpp"
#include "openpost/core/units.hpp"
#include "openpost/math/frames.hpp"

namespace openpost::atmosphere {
namespace {

math::TableSpec table(const char* name, std::vector<double> x, std::vector<double> f, const char* argument = "ALTITO") {
  math::TableSpec spec;
  spec.name = name;
  spec.argument_names = {argument};
  spec.breakpoints = {std::move(x)};
  spec.values = std::move(f);
  return spec;
}

constexpr double ft = kFoot_m;
constexpr double omega_rad_s = 7.292115e-5;  // WGS-84, as the NESC data use (README 1.2)

TEST(Wind, SteadyWesterlyOfNescCase7GivesThe20FtPerSecondAirspeedOfASphereAtRest) {
  // NESC case 7: "steady 20 ft/s wind from due West" over a rotating WGS-84 Earth; the sphere
  // starts at rest relative to the Earth at latitude 0, longitude 0, 30 000 ft (README: TAS at
  // t = 0 is 11.849676 kt = 20.000 ft/s, drag pushes east). Meteorological form: FROM 270 deg.
  WindSpeedAzimuthSettings settings;
  settings.speed_m_s = table("VW", {0.0, 20000.0}, {20.0 * ft, 20.0 * ft});
  settings.azimuth_rad = table("AZW", {0.0, 20000.0}, {270.0 * kDegToRad, 270.0 * kDegToRad});
  const Wind wind = make_wind(settings);
  const double h = 30000.0 * ft;
  const Vec3 w_G = wind.wind_G(h);
  EXPECT_NEAR(w_G.x(), 0.0, 1e-12);
  EXPECT_NEAR(w_G.y(), 20.0 * ft, 1e-12);  // the air moves east
  EXPECT_EQ(w_G.z(), 0.0);

  const Vec3 r_I(6378137.0 + h, 0.0, 0.0);
  const Vec3 omega_I(0.0, 0.0, omega_rad_s);
  const Vec3 v_I = omega_I.cross(r_I);  // at rest relative to the Earth
  const Mat3 C_GI = math::make_C_GI(0.0, 0.0);
  const Vec3 v_rel_I = air_relative_velocity_I(v_I, r_I, omega_I, wind_I(w_G, C_GI));
  EXPECT_NEAR((v_rel_I - Vec3(0.0, -20.0 * ft, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(v_rel_I.norm() / ft, 20.0, 1e-9);
  EXPECT_NEAR(v_rel_I.norm() / (kNauticalMile_m / 3600.0), 11.849676, 1e-6);  // the NESC TAS, kt

  // The same wind as vector data (TOWARD 90 deg, bias 0) and as an east component.
  settings.azimuth_rad = table("AZW", {0.0, 20000.0}, {90.0 * kDegToRad, 90.0 * kDegToRad});
  settings.azimuth_bias_rad = kVectorAzimuthBias_rad;
  EXPECT_NEAR((make_wind(settings).wind_G(h) - w_G).norm(), 0.0, 1e-12);
  WindComponentSettings components;
  components.east_m_s = table("VWIND", {0.0, 20000.0}, {20.0 * ft, 20.0 * ft});
  EXPECT_NEAR((make_wind(components).wind_G(h) - w_G).norm(), 0.0, 1e-13);  // cos(450 deg) ~ 1e-16
}

TEST(Wind, AzimuthBiasConventions) {
  // Eq. IV-16: a north wind (FROM 0 deg, meteorological) blows south; vector 0 deg blows north.
  WindSpeedAzimuthSettings settings;
  settings.speed_m_s = table("VW", {0.0, 1.0}, {10.0, 10.0});
  settings.azimuth_rad = table("AZW", {0.0, 1.0}, {0.0, 0.0});
  EXPECT_NEAR((make_wind(settings).wind_G(0.5) - Vec3(-10.0, 0.0, 0.0)).norm(), 0.0, 1e-14);
  settings.azimuth_bias_rad = kVectorAzimuthBias_rad;
  EXPECT_NEAR((make_wind(settings).wind_G(0.5) - Vec3(10.0, 0.0, 0.0)).norm(), 0.0, 1e-14);
  // A south-west wind (FROM 225 deg) blows toward the north-east.
  settings.azimuth_rad = table("AZW", {0.0, 1.0}, {225.0 * kDegToRad, 225.0 * kDegToRad});
  settings.azimuth_bias_rad = kMeteorologicalAzimuthBias_rad;
  const double c = 10.0 / std::numbers::sqrt2;
  EXPECT_NEAR((make_wind(settings).wind_G(0.5) - Vec3(c, c, 0.0)).norm(), 0.0, 1e-13);
}

TEST(Wind, LinearShearAtAnInclinedSite) {
  // East wind rising linearly from 0 at the ground to 30 m/s at 10 km, 4 m/s updraft (down
  // -4); at 2.5 km: 7.5 m/s east. At geocentric latitude 30 deg, inertial longitude 45 deg, east
  // is (-sin 45, cos 45, 0) and down is minus the radial unit vector.
  WindComponentSettings settings;
  settings.east_m_s = table("VWIND", {0.0, 10000.0}, {0.0, 30.0});
  settings.down_m_s = table("WWIND", {0.0, 10000.0}, {-4.0, -4.0});
  const Wind wind = make_wind(settings);
  EXPECT_EQ(wind.argument_name(), "ALTITO");
  const double lat = 30.0 * kDegToRad, lon = 45.0 * kDegToRad;
  const Vec3 east(-std::sin(lon), std::cos(lon), 0.0);
  const Vec3 up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  const Vec3 w_I = wind_I(wind.wind_G(2500.0), math::make_C_GI(lat, lon));
  EXPECT_NEAR((w_I - (7.5 * east + 4.0 * up)).norm(), 0.0, 1e-12);

  const Vec3 r_I = 6.4e6 * up;
  const Vec3 omega_I(0.0, 0.0, omega_rad_s);
  const Vec3 v_I(100.0, -200.0, 300.0);
  const Vec3 expected = v_I - omega_I.cross(r_I) - 7.5 * east - 4.0 * up;
  EXPECT_NEAR((air_relative_velocity_I(v_I, r_I, omega_I, w_I) - expected).norm(), 0.0, 1e-9);
}

TEST(Wind, CalmAirRotatesWithThePlanet) {
  const Wind wind = make_wind(CalmWindSettings{});
  EXPECT_TRUE(wind.calm());
  EXPECT_EQ(wind.wind_G(1e4), Vec3::Zero());
  const Vec3 r_I(7e6, 0.0, 0.0), omega_I(0.0, 0.0, omega_rad_s);
  EXPECT_NEAR(air_relative_velocity_I(omega_I.cross(r_I), r_I, omega_I, Vec3::Zero()).norm(), 0.0, 1e-12);
}

TEST(Wind, TablesMustShareOneArgumentAndComponentsNeedATable) {
  WindComponentSettings settings;
  settings.north_m_s = table("UWIND", {0.0, 1.0}, {1.0, 1.0}, "ALTITO");
  settings.east_m_s = table("VWIND", {0.0, 1.0}, {1.0, 1.0}, "TIME");
  Diagnostics diags;
  EXPECT_FALSE(make_wind(settings, diags));
  ASSERT_EQ(diags.error_count(), 1U);
  EXPECT_EQ(diags.items().front().id, messages::wind_argument_mismatch.id);

  Diagnostics none;
  EXPECT_FALSE(make_wind(WindComponentSettings{}, none));
  ASSERT_EQ(none.error_count(), 1U);
  EXPECT_EQ(none.items().front().id, messages::wind_table_missing.id);
}

TEST(Wind, ScaleMultipliesTheWholeVectorInBothForms) {
  // WNDSCL = 0.5 halves every component, exactly (a power of two); WNDSCL = 1 is the wind itself.
  WindComponentSettings components;
  components.north_m_s = table("UWIND", {0.0, 1000.0}, {3.0, 7.0});
  components.east_m_s = table("VWIND", {0.0, 1000.0}, {-5.0, 11.0});
  components.down_m_s = table("WWIND", {0.0, 1000.0}, {-1.5, 0.25});
  WindSpeedAzimuthSettings polar;
  polar.speed_m_s = table("VW", {0.0, 1000.0}, {10.0, 30.0});
  polar.azimuth_rad = table("AZW", {0.0, 1000.0}, {0.3, 2.1});
  polar.down_m_s = components.down_m_s;
  const Vec3 nominal_components = make_wind(components).wind_G(400.0);
  const Vec3 nominal_polar = make_wind(polar).wind_G(400.0);
  EXPECT_NEAR((nominal_components - Vec3(4.6, 1.4, -0.8)).norm(), 0.0, 1e-14);
  components.scale = 0.5;
  polar.scale = 0.5;
  EXPECT_EQ(make_wind(components).wind_G(400.0), 0.5 * nominal_components);
  EXPECT_EQ(make_wind(polar).wind_G(400.0), 0.5 * nominal_polar);

  // A scale that is not > 0 (a dispersion's draw) is refused.
  for (const double bad : {0.0, -0.5, std::numeric_limits<double>::quiet_NaN()}) {
    components.scale = bad;
    polar.scale = bad;
    Diagnostics diags;
    EXPECT_FALSE(make_wind(components, diags));
    EXPECT_FALSE(make_wind(polar, diags));
    ASSERT_EQ(diags.error_count(), 2U) << bad;
    EXPECT_EQ(diags.items().front().id, messages::setting_invalid.id);
  }
}

}  // namespace
}  // namespace openpost::atmosphere
