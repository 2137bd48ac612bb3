// Gravity (Eqs. IV-2 to IV-4): the NESC check-case starting values, the acceleration against the
// numerical gradient of the potential, closed forms on the axis and the equator (the signs of
// J3 and J4), the point-mass limit, and the settings and factory.

#include "openpost/planet/gravity_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "openpost/planet/presets.hpp"

namespace openpost::planet {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// "These values reproduce the t = 0 rows of SIMs 03-06 to the precision written, which is about
// 1e-10 relative" (refdata/nesc/README.md section 1.2).
constexpr double kNescRelTol = 1e-10;

TEST(Gravity, NescCase1StartJ2) {
  // Case 1 at t = 0: r = a + 30 000 ft on the equator of the WGS 84 Earth, J2 gravitation:
  // localGravity_ft_s2 = 32.10653595191867 (SIM 05; README section 1.2 and 1.3: the magnitude of
  // gravitation, no centrifugal term; SIMs 03-06 report 32.10653595).
  const GravityField field = make_gravity_field(ZonalGravitySettings{.max_degree = 2}, kWgs84);
  const Vec3 r_I(kWgs84.equatorial_radius_m + 30000.0 * kFoot_m, 0.0, 0.0);
  const double g_ft_s2 = gravity_acceleration_I(field, r_I).norm() / kFoot_m;
  EXPECT_NEAR(g_ft_s2, 32.10653595191867, kNescRelTol * 32.1);
  EXPECT_NEAR(g_ft_s2, 32.10653595, 0.5e-8);
  // The tolerance tells the J2 values apart: the original WGS 84 J2 = 1.08262998905e-3
  // (README: "would give ...5960") misses SIM 05 by 2.4e-10 relative.
  PlanetConstants other = kWgs84;
  other.j2 = 1.08262998905e-3;
  const GravityField other_field = make_gravity_field(ZonalGravitySettings{.max_degree = 2}, other);
  const double g_other = gravity_acceleration_I(other_field, r_I).norm() / kFoot_m;
  EXPECT_GT(std::abs(g_other - 32.10653595191867), kNescRelTol * 32.1);
}

TEST(Gravity, NescCase4StartPointMass) {
  // Case 4 at t = 0: r = r2 + 30 000 ft on the round Earth, 1/R^2 gravitation:
  // localGravity_ft_s2 = 32.12631207052 (README section 1.2).
  const GravityField field = make_gravity_field(PointMassGravitySettings{}, kSphere);
  const Vec3 r_I(kSphere.equatorial_radius_m + 30000.0 * kFoot_m, 0.0, 0.0);
  EXPECT_NEAR(gravity_acceleration_I(field, r_I).norm() / kFoot_m, 32.12631207052,
              kNescRelTol * 32.1);
  // Inverse-square and pointing at the centre.
  const Vec3 g_I = gravity_acceleration_I(field, Vec3(1e7, -2e7, 3e7));
  EXPECT_LT((g_I.normalized() + Vec3(1e7, -2e7, 3e7).normalized()).norm(), 4 * kEps);
}

// The gradient of Eq. IV-2 by central differences, step `step_m` along each axis.
Vec3 numerical_gradient(const GravityField& field, const Vec3& r_I, double step_m) {
  Vec3 grad;
  for (int i = 0; i < 3; ++i) {
    Vec3 plus = r_I, minus = r_I;
    plus[i] += step_m;
    minus[i] -= step_m;
    grad[i] = (gravity_potential_m2_s2(field, plus) - gravity_potential_m2_s2(field, minus)) /
              (plus[i] - minus[i]);
  }
  return grad;
}

TEST(Gravity, AccelerationIsTheGradientOfThePotential) {
  // Eqs. IV-3/IV-4 against grad U of Eq. IV-2. With g0 = MU/r^2, the size of the largest term,
  // and step 1e-5 r: the truncation error is step^2/6 |U'''| ~ 1e-10 g0 (U''' ~ 6 g0 / r^2 for
  // the 1/r term, a few times that with the exaggerated J's) and the rounding error
  // eps |U| / step = eps g0 r / step ~ 2e-11 g0. Tolerance 2e-9 g0, about 10 times that budget
  // (not relative to |g|, which the exaggerated J's nearly cancel at the poles), so each harmonic
  // is checked to better than 1e-4 of its own size for the Earth's J's and to 2e-8 of it for the
  // exaggerated set, where every term is large.
  const PlanetConstants exaggerated{.equatorial_radius_m = 6.4e6,
                                    .polar_radius_m = 6.3e6,
                                    .mu_m3_s2 = 4e14,
                                    .j2 = 0.1,
                                    .j3 = -0.05,
                                    .j4 = 0.08};
  for (const PlanetConstants& planet : {kSmithsonian, exaggerated}) {
    const GravityField field = make_gravity_field(ZonalGravitySettings{}, planet);
    for (double r : {6.4e6, 7.0e6, 4.2e7, 1e8})
      for (double lat_deg : {-90.0, -63.0, -20.0, 0.0, 5.0, 45.0, 71.0, 90.0})
        for (double lon_deg : {0.0, 123.0}) {
          const double lat = lat_deg * kDeg, lon = lon_deg * kDeg;
          const Vec3 r_I =
              r * Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
          const Vec3 g_I = gravity_acceleration_I(field, r_I);
          const double g0 = planet.mu_m3_s2 / (r * r);
          EXPECT_LT((g_I - numerical_gradient(field, r_I, 1e-5 * r)).norm(), 2e-9 * g0)
              << r << " " << lat_deg << " " << lon_deg;
        }
  }
}

// The Smithsonian field with only the harmonics given, to isolate a term.
GravityField single_harmonic(double j2, double j3, double j4,
                             const PlanetConstants& base = kSmithsonian) {
  PlanetConstants p = base;
  p.j2 = j2;
  p.j3 = j3;
  p.j4 = j4;
  return make_gravity_field(ZonalGravitySettings{}, p);
}

TEST(Gravity, J3MakesTheNorthPoleHeavier) {
  // On the axis Eq. IV-2's J3 term is U3 = -MU J3 RE^3 sign(z) / r^4, so dU3/dz = +4 MU J3
  // RE^3 / r^5 at both poles. With the Earth's J3 < 0 that adds to the pull at the north pole and
  // takes from it at the south pole: |g_N| - |g_S| = -8 MU J3 RE^3 / r^5 > 0 (the "pear").
  // Tolerance: 4 eps |g| (the difference of two values of size |g|).
  const double mu = kSmithsonian.mu_m3_s2, re = kSmithsonian.equatorial_radius_m;
  const double j3 = kSmithsonian.j3;
  ASSERT_LT(j3, 0.0);
  const GravityField field = single_harmonic(0.0, j3, 0.0);
  const double r = 6.5e6;
  const Vec3 g_north = gravity_acceleration_I(field, Vec3(0, 0, r));
  const Vec3 g_south = gravity_acceleration_I(field, Vec3(0, 0, -r));
  const double g0 = mu / (r * r);
  EXPECT_NEAR(g_north.z(), -g0 + 4 * mu * j3 * std::pow(re, 3) / std::pow(r, 5), 4 * kEps * g0);
  EXPECT_NEAR(g_south.z(), g0 + 4 * mu * j3 * std::pow(re, 3) / std::pow(r, 5), 4 * kEps * g0);
  EXPECT_GT(g_north.norm(), g_south.norm());
  EXPECT_NEAR(g_north.norm() - g_south.norm(), -8 * mu * j3 * std::pow(re, 3) / std::pow(r, 5),
              4 * kEps * g0);
  // On the equator the J3 term pulls along the axis: dU3/dz = 1.5 MU J3 RE^3 / r^5 (southward
  // for J3 < 0), and the radial part is the point mass's.
  const Vec3 g_eq = gravity_acceleration_I(field, Vec3(r, 0, 0));
  EXPECT_NEAR(g_eq.z(), 1.5 * mu * j3 * std::pow(re, 3) / std::pow(r, 5), 4 * kEps * g0);
  EXPECT_NEAR(g_eq.x(), -g0, 4 * kEps * g0);
}

TEST(Gravity, OnlyJ3BreaksNorthSouthSymmetry) {
  // J2 and J4 are even in z; the mirror image of the Smithsonian field's asymmetry is J3's alone.
  const GravityField full = make_gravity_field(ZonalGravitySettings{}, kSmithsonian);
  const GravityField even = single_harmonic(kSmithsonian.j2, 0.0, kSmithsonian.j4);
  const GravityField odd = single_harmonic(0.0, kSmithsonian.j3, 0.0);
  const Vec3 r_I(3e6, 4e6, 4.5e6);
  const Vec3 mirrored_I(r_I.x(), r_I.y(), -r_I.z());
  const auto asymmetry = [&](const GravityField& f) {
    const Vec3 a = gravity_acceleration_I(f, r_I), b = gravity_acceleration_I(f, mirrored_I);
    return Vec3(a.x() - b.x(), a.y() - b.y(), a.z() + b.z());
  };
  const double g = gravity_acceleration_I(full, r_I).norm();
  EXPECT_LT(asymmetry(even).norm(), 4 * kEps * g);
  EXPECT_LT((asymmetry(full) - asymmetry(odd)).norm(), 8 * kEps * g);
  EXPECT_GT(asymmetry(odd).norm(), 1e-6 * g);
}

TEST(Gravity, J4AtThePoleAndTheEquator) {
  // Eq. IV-2's J4 term on the axis is U4 = -MU J4 RE^4 / r^5 (P4(1) = 1), on the equator
  // -3/8 MU J4 RE^4 / r^5 (P4(0) = 3/8): g_r = -MU/r^2 (1 - 5 J4 (RE/r)^4) at the pole and
  // -MU/r^2 (1 - 15/8 J4 (RE/r)^4) on the equator. The Earth's J4 < 0 pulls harder at both.
  const double mu = kSmithsonian.mu_m3_s2, re = kSmithsonian.equatorial_radius_m;
  const double j4 = kSmithsonian.j4;
  ASSERT_LT(j4, 0.0);
  const GravityField field = single_harmonic(0.0, 0.0, j4);
  for (double r : {6.4e6, 8e6, 4.2e7}) {
    const double g0 = mu / (r * r), q = std::pow(re / r, 4);
    const Vec3 g_pole = gravity_acceleration_I(field, Vec3(0, 0, r));
    EXPECT_NEAR(g_pole.z(), -g0 * (1 - 5 * j4 * q), 4 * kEps * g0);
    EXPECT_EQ(g_pole.x(), 0.0);
    EXPECT_LT(g_pole.z(), -g0);
    const Vec3 g_eq = gravity_acceleration_I(field, Vec3(0, -r, 0));
    EXPECT_NEAR(g_eq.y(), g0 * (1 - 15.0 / 8.0 * j4 * q), 4 * kEps * g0);
    EXPECT_EQ(g_eq.z(), 0.0);
  }
}

TEST(Gravity, J2OnTheEquatorAndThePointMassLimit) {
  // J2 alone on the equator: g = -MU/r^2 (1 + 3/2 J2 (RE/r)^2) (Eq. IV-3 with Z = 0), so the
  // relative departure from the point mass falls as (RE/r)^2; with J2 = J3 = J4 = 0 the zonal
  // field is the point mass.
  const PlanetConstants& p = kFisher1960;
  const GravityField j2_field = make_gravity_field(ZonalGravitySettings{.max_degree = 2}, p);
  const GravityField point = make_gravity_field(PointMassGravitySettings{}, p);
  for (double r : {p.equatorial_radius_m, 1e7, 1e8, 1e10}) {
    const Vec3 r_I(r * std::cos(0.4), r * std::sin(0.4), 0.0);
    const double g0 = p.mu_m3_s2 / (r * r);
    const double ratio =
        gravity_acceleration_I(j2_field, r_I).norm() / gravity_acceleration_I(point, r_I).norm();
    EXPECT_NEAR(ratio - 1.0, 1.5 * p.j2 * std::pow(p.equatorial_radius_m / r, 2), 4 * kEps);
    EXPECT_NEAR(gravity_acceleration_I(point, r_I).norm(), g0, 4 * kEps * g0);
  }
  const GravityField zero = single_harmonic(0.0, 0.0, 0.0, p);
  for (const Vec3& r_I : {Vec3(7e6, 0, 0), Vec3(1e6, -2e6, 6e6), Vec3(0, 0, -7e6)}) {
    const Vec3 g = gravity_acceleration_I(point, r_I);
    EXPECT_LT((gravity_acceleration_I(zero, r_I) - g).norm(), 4 * kEps * g.norm());
    EXPECT_NEAR(gravity_potential_m2_s2(zero, r_I), gravity_potential_m2_s2(point, r_I),
                4 * kEps * gravity_potential_m2_s2(point, r_I));
  }
}

TEST(GravityFactory, DegreeSelectsTheHarmonics) {
  const auto zonal = [](int degree) {
    return std::get<ZonalField>(
        make_gravity_field(ZonalGravitySettings{.max_degree = degree}, kSmithsonian));
  };
  EXPECT_EQ(zonal(2).j3, 0.0);
  EXPECT_EQ(zonal(2).j4, 0.0);
  EXPECT_EQ(zonal(3).j3, kSmithsonian.j3);
  EXPECT_EQ(zonal(3).j4, 0.0);
  EXPECT_EQ(zonal(4).j2, kSmithsonian.j2);
  EXPECT_EQ(zonal(4).j4, kSmithsonian.j4);
  EXPECT_EQ(zonal(4).reference_radius_m, kSmithsonian.equatorial_radius_m);
  EXPECT_EQ(zonal(4).mu_m3_s2, kSmithsonian.mu_m3_s2);
  EXPECT_TRUE(std::holds_alternative<PointMassField>(
      make_gravity_field(PointMassGravitySettings{}, kSmithsonian)));
}

TEST(GravityFactory, RefusesInvalidSettings) {
  const GravitySettings degree5 = ZonalGravitySettings{.max_degree = 5};
  const Diagnostics d = validate(degree5);
  ASSERT_EQ(d.items().size(), 1U);
  EXPECT_EQ(d.items()[0].id, "GRAVITY_DEGREE_UNSUPPORTED");
  EXPECT_EQ(d.items()[0].message, "zonal gravity of degree 5 is not available; degrees 2 to 4 are");
  EXPECT_TRUE(validate(GravitySettings{PointMassGravitySettings{}}).empty());
  EXPECT_THROW((void)make_gravity_field(degree5, kWgs84), DiagnosticError);
  PlanetConstants massless = kWgs84;
  massless.mu_m3_s2 = 0.0;
  try {
    (void)make_gravity_field(PointMassGravitySettings{}, massless);
    FAIL() << "no exception";
  } catch (const DiagnosticError& e) {
    EXPECT_EQ(e.diagnostic().id, "PLANET_VALUE_NOT_POSITIVE");
  }
}

TEST(GravityFactory, DeckNames) {
  const auto names = gravity_model_names();
  ASSERT_EQ(names.size(), 3U);
  EXPECT_EQ(names[0], "POINT");
  EXPECT_EQ(names[1], "J2");
  EXPECT_EQ(names[2], "J4");
  EXPECT_TRUE(std::holds_alternative<PointMassGravitySettings>(*gravity_settings_named("point")));
  EXPECT_EQ(std::get<ZonalGravitySettings>(*gravity_settings_named("J2")).max_degree, 2);
  EXPECT_EQ(std::get<ZonalGravitySettings>(*gravity_settings_named("j4")).max_degree, 4);
  EXPECT_FALSE(gravity_settings_named("J3").has_value());
}

}  // namespace
}  // namespace openpost::planet
