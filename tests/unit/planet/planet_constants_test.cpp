// Planet constants: each preset against the figures of its source (read back in the source's
// units), the lookup by name, and validate()'s messages.
//
// Tolerances: a preset stores source * 0.3048 (or 0.3048^3) rounded once to double, so reading it
// back in feet is exact to 2 ulp (relative 4.5e-16); 1e-15 relative is used. Derived figures
// (flattening, polar radius) are compared at the precision their source prints.

#include "openpost/planet/planet_constants.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "openpost/planet/presets.hpp"
#include "openpost/planet/spheroid.hpp"

namespace openpost::planet {
namespace {

constexpr double kRelTol = 1e-15;
constexpr double kCubicFoot = kFoot_m * kFoot_m * kFoot_m;

std::vector<std::string> ids(const Diagnostics& diagnostics) {
  std::vector<std::string> out;
  for (const Diagnostic& d : diagnostics.items()) out.push_back(d.id);
  return out;
}

TEST(PlanetPresets, Fisher1960IsTheManualsPreloadedModel) {
  // Manual Section IV, p. IV-1 (OCR text, digits confirmed by two independent transcriptions of
  // the same page, docs/planet.md): RE = 2.0925741e7 ft, RP = 2.0855590e7 ft,
  // OMEGA = 7.29211e-5 rad/s, MU = 1.4076539e16 ft^3/s^2, J2 = 1.0823e-3, J3 = J4 = 0.
  const PlanetConstants& p = kFisher1960;
  EXPECT_NEAR(p.equatorial_radius_m / kFoot_m, 2.0925741e7, kRelTol * 2.1e7);
  EXPECT_NEAR(p.polar_radius_m / kFoot_m, 2.0855590e7, kRelTol * 2.1e7);
  EXPECT_EQ(p.rotation_rate_rad_s, 7.29211e-5);
  EXPECT_NEAR(p.mu_m3_s2 / kCubicFoot, 1.4076539e16, kRelTol * 1.41e16);
  EXPECT_EQ(p.j2, 1.0823e-3);
  EXPECT_EQ(p.j3, 0.0);
  EXPECT_EQ(p.j4, 0.0);
  // Cross-check of the OCR digits: PROJ's `fschr60` (numerical_data.md 4.1) has
  // a = 20925741.470 ft and 1/f = 298.3; the manual's radii give 1/f = 298.296 (RE is a rounded
  // to 8 digits; RP is the manual's own).
  EXPECT_NEAR(p.equatorial_radius_m / kFoot_m, 20925741.470, 0.5);
  EXPECT_NEAR(1.0 / Spheroid(p).flattening(), 298.3, 0.01);
}

TEST(PlanetPresets, SmithsonianIsTheManualsExample) {
  // Manual Section IV, p. IV-1: J2 = 1.082639e-3, J3 = -2.565e-6, J4 = -1.608e-6,
  // MU = 1.407645794e16 ft^3/s^2, OMEGA = 7.29211515e-5 rad/s, RE = 2.092566273e7 ft and
  // RP = 2.085550242e7 ft (the OCR reads "2.08550242", one digit short; docs/planet.md).
  // MU, RE and J2-J4 also appear, identically, in the low-thrust orbit-transfer problem of
  // Betts, "Practical Methods for Optimal Control" (mu = 1.407645794e16, Re = 20925662.73 ft).
  const PlanetConstants& p = kSmithsonian;
  EXPECT_NEAR(p.equatorial_radius_m / kFoot_m, 2.092566273e7, kRelTol * 2.1e7);
  EXPECT_NEAR(p.polar_radius_m / kFoot_m, 2.085550242e7, kRelTol * 2.1e7);
  EXPECT_EQ(p.rotation_rate_rad_s, 7.29211515e-5);
  EXPECT_NEAR(p.mu_m3_s2 / kCubicFoot, 1.407645794e16, kRelTol * 1.41e16);
  EXPECT_EQ(p.j2, 1.082639e-3);
  EXPECT_EQ(p.j3, -2.565e-6);
  EXPECT_EQ(p.j4, -1.608e-6);
  // The reading of RP: it makes 1/f = 298.255, as satellite geodesy of the time found (Fischer
  // 1960: 298.3, WGS 72: 298.26); the literal OCR digits would make 1/f = 296.24.
  EXPECT_NEAR(1.0 / Spheroid(p).flattening(), 298.255, 0.001);
}

TEST(PlanetPresets, Wgs84IsTheDefiningConstantsWithTheNescJ2) {
  // NIMA TR8350.2 (3rd ed.) defining constants; J2 as in refdata/nesc/README.md section 1.2.
  const PlanetConstants& p = kWgs84;
  EXPECT_EQ(p.equatorial_radius_m, 6378137.0);
  EXPECT_EQ(p.mu_m3_s2, 3.986004418e14);
  EXPECT_EQ(p.rotation_rate_rad_s, 7.292115e-5);
  EXPECT_EQ(p.j2, 0.00108262982);
  EXPECT_EQ(p.j3, 0.0);
  EXPECT_EQ(p.j4, 0.0);
  // b = 6356752.3142 m (TR8350.2 table 3.3; numerical_data.md 4.1), printed to 0.1 mm.
  EXPECT_NEAR(p.polar_radius_m, 6356752.3142, 0.5e-4);
  EXPECT_NEAR(1.0 / Spheroid(p).flattening(), 298.257223563, 1e-8);
  // The NESC J2 is -sqrt(5) Cbar_2,0 = 1.08262982131e-3 (numerical_data.md 4.2) rounded to 9
  // significant digits: within half a unit of the 9th.
  EXPECT_NEAR(p.j2, -std::sqrt(5.0) * -0.484166774985e-3, 0.5e-11);
}

TEST(PlanetPresets, SphereIsNescCase4sRoundNonRotatingEarth) {
  // refdata/nesc/README.md section 1.2: r2 = 6 371 007.1809 m, WGS 84 mu, 1/R^2 gravity, and
  // "round non-rotating Earth" (case 4's title, README section 1).
  const PlanetConstants& p = kSphere;
  EXPECT_EQ(p.equatorial_radius_m, 6371007.1809);
  EXPECT_EQ(p.polar_radius_m, 6371007.1809);
  EXPECT_EQ(p.mu_m3_s2, 3.986004418e14);
  EXPECT_EQ(p.rotation_rate_rad_s, 0.0);
  EXPECT_EQ(p.j2, 0.0);
  // 20 902 254.530512 ft (README section 1.2), to the 1e-6 ft it prints.
  EXPECT_NEAR(p.equatorial_radius_m / kFoot_m, 20902254.530512, 1e-6);
}

TEST(PlanetPresets, LookupByNameIgnoresCase) {
  const auto names = planet_preset_names();
  ASSERT_EQ(names.size(), 4U);
  EXPECT_EQ(names[0], "FISHER1960");  // POST's default comes first
  for (std::string_view name : names) {
    const auto p = planet_preset(name);
    ASSERT_TRUE(p.has_value()) << name;
    EXPECT_TRUE(validate(*p).empty()) << name;
  }
  EXPECT_EQ(planet_preset("wgs84")->equatorial_radius_m, kWgs84.equatorial_radius_m);
  EXPECT_EQ(planet_preset("Smithsonian")->j3, kSmithsonian.j3);
  EXPECT_FALSE(planet_preset("WGS-84").has_value());
  EXPECT_FALSE(planet_preset("").has_value());
  EXPECT_FALSE(planet_preset("FISHER19600").has_value());
}

TEST(PlanetConstantsValidate, AnyPlanetByInput) {
  // Mars (a body POST can fly by input): values need only be plausible here.
  const PlanetConstants mars{.equatorial_radius_m = 3396190.0,
                             .polar_radius_m = 3376200.0,
                             .rotation_rate_rad_s = 7.088218e-5,
                             .mu_m3_s2 = 4.282837e13,
                             .j2 = 1.96045e-3,
                             .j3 = 3.145e-5,
                             .j4 = -1.538e-5};
  EXPECT_TRUE(validate(mars).empty());
  // Retrograde rotation and a sphere are allowed.
  PlanetConstants venus = mars;
  venus.rotation_rate_rad_s = -2.99e-7;
  venus.polar_radius_m = venus.equatorial_radius_m;
  EXPECT_TRUE(validate(venus).empty());
}

TEST(PlanetConstantsValidate, ReportsEveryProblem) {
  PlanetConstants p = kWgs84;
  p.equatorial_radius_m = 0.0;
  p.polar_radius_m = -1.0;
  p.mu_m3_s2 = -3.0;
  const Diagnostics d = validate(p);
  EXPECT_EQ(ids(d),
            (std::vector<std::string>{"PLANET_VALUE_NOT_POSITIVE", "PLANET_VALUE_NOT_POSITIVE",
                                      "PLANET_VALUE_NOT_POSITIVE"}));
  EXPECT_EQ(d.items()[0].message, "planet constant RE = 0 m is not positive");
  EXPECT_EQ(d.items()[2].message, "planet constant MU = -3 m^3/s^2 is not positive");
  EXPECT_EQ(d.items()[0].expected, "a value > 0");
}

TEST(PlanetConstantsValidate, ProlateIsRejected) {
  PlanetConstants p = kWgs84;
  p.polar_radius_m = p.equatorial_radius_m + 1.0;
  const Diagnostics d = validate(p);
  ASSERT_EQ(ids(d), std::vector<std::string>{"PLANET_POLAR_RADIUS_EXCEEDS_EQUATORIAL"});
  EXPECT_EQ(d.items()[0].expected, "RP <= RE");
}

TEST(PlanetConstantsValidate, NonFiniteValuesAreNamedOnce) {
  PlanetConstants p = kSmithsonian;
  p.j4 = std::numeric_limits<double>::quiet_NaN();
  p.equatorial_radius_m = std::numeric_limits<double>::infinity();
  p.rotation_rate_rad_s = -std::numeric_limits<double>::infinity();
  const Diagnostics d = validate(p);
  EXPECT_EQ(ids(d), (std::vector<std::string>{"PLANET_VALUE_NOT_FINITE", "PLANET_VALUE_NOT_FINITE",
                                              "PLANET_VALUE_NOT_FINITE"}));
  EXPECT_NE(d.items()[0].message.find("RE"), std::string::npos);
  EXPECT_NE(d.items()[1].message.find("OMEGA"), std::string::npos);
  EXPECT_NE(d.items()[2].message.find("J4"), std::string::npos);
}

TEST(Spheroid, RefusesRadiiThatValidateRejects) {
  PlanetConstants p = kWgs84;
  p.polar_radius_m = 0.0;
  EXPECT_THROW({ [[maybe_unused]] const Spheroid s(p); }, DiagnosticError);
  p = kWgs84;
  p.mu_m3_s2 = 0.0;  // a shape needs its radii only
  EXPECT_NO_THROW({ [[maybe_unused]] const Spheroid s(p); });
  try {
    p = kWgs84;
    p.equatorial_radius_m = 1.0;
    [[maybe_unused]] const Spheroid s(p);
    FAIL() << "no exception";
  } catch (const DiagnosticError& e) {
    EXPECT_EQ(e.diagnostic().id, "PLANET_POLAR_RADIUS_EXCEEDS_EQUATORIAL");
  }
}

TEST(Spheroid, SurfaceRadiusIsThePolarEquationOfTheEllipse) {
  // Eq. IV-1 at the equator and the poles gives the semi-axes; at any phi_c the point
  // R_s (cos phi_c, sin phi_c) lies on the ellipse x^2/a^2 + z^2/b^2 = 1 (to a few ulp).
  const Spheroid s(kWgs84);
  const double a = s.equatorial_radius_m(), b = s.polar_radius_m();
  EXPECT_NEAR(s.surface_radius_m(0.0), a, 1e-9);
  EXPECT_NEAR(s.surface_radius_m(std::numbers::pi / 2), b, 1e-9);
  EXPECT_NEAR(s.surface_radius_m(-std::numbers::pi / 2), b, 1e-9);
  for (double deg = -90.0; deg <= 90.0; deg += 7.5) {
    const double phi = deg * std::numbers::pi / 180.0;
    const double rs = s.surface_radius_m(phi);
    const double x = rs * std::cos(phi), z = rs * std::sin(phi);
    EXPECT_NEAR(x * x / (a * a) + z * z / (b * b), 1.0, 1e-15) << deg;
  }
  EXPECT_EQ(s.k(), (a / b) * (a / b));
}

}  // namespace
}  // namespace openpost::planet
