// Tests for the aerodynamic forces of Eqs. V-14 to V-21. Expected values are hand-worked from the
// manual's definitions (docs/aerodynamics.md): C_D along, and C_L normal to, the projection of the
// relative velocity on the x_B z_B plane, C_Y along y_B, C_A along -x_B, C_N along -z_B; and the
// NESC cannonball (NASA/TM-2015-218675, case 6, ../shared/refdata/nesc/README.md section 1.5).
// Tolerances cover rounding only (a few ulps of the quantities compared) unless stated.

#include "openpost/vehicle/aerodynamics.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "openpost/core/units.hpp"
#include "openpost/math/angle_extraction.hpp"
#include "openpost/math/frames.hpp"
#include "openpost/vehicle/messages.hpp"
#include "table_specs.hpp"

namespace openpost::vehicle {
namespace {

using test_support::constant_spec;

constexpr double deg = std::numbers::pi / 180.0;
constexpr double tol = 1e-14;  // coefficients of order 1
constexpr VariableId kAlpha = variable_id("ALPHA");
constexpr VariableId kMach = variable_id("MACH");

// A model whose coefficients are constants (one-breakpoint tables in MACH).
AerodynamicsModel constant_model(AeroForm form, double first, double second, double cy, double area_m2 = 2.0) {
  AerodynamicsSettings s;
  s.form = form;
  s.reference_area_m2 = area_m2;
  s.drag_or_axial = {constant_spec("C1", "MACH", first)};
  s.lift_or_normal = {constant_spec("C2", "MACH", second)};
  s.side = {constant_spec("C3", "MACH", cy)};
  Diagnostics diags;
  std::optional<AerodynamicsModel> model = make_aerodynamics(s, diags);
  EXPECT_TRUE(diags.empty());
  return model.value();
}

VariableValues at_mach(double mach) {
  VariableValues v;
  v[kMach] = mach;
  return v;
}

void expect_vec_near(const Vec3& actual, const Vec3& expected, double tolerance) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

TEST(LiftDragAxialNormal, HandValuesOfEqV14) {
  const AeroCoefficients zero = from_lift_drag(0.5, 1.0, 0.1, 0.0);
  EXPECT_EQ(zero.ca, 0.5);
  EXPECT_EQ(zero.cn, 1.0);
  // alpha = 30 deg: C_A = 0.5 cos 30 - 1.0 sin 30 = 0.4330127 - 0.5, C_N = 0.5 sin 30 + cos 30.
  const AeroCoefficients thirty = from_lift_drag(0.5, 1.0, 0.1, 30.0 * deg);
  EXPECT_NEAR(thirty.ca, 0.25 * std::sqrt(3.0) - 0.5, tol);
  EXPECT_NEAR(thirty.cn, 0.25 + 0.5 * std::sqrt(3.0), tol);
  EXPECT_EQ(thirty.cy, 0.1);
  // alpha = 90 deg: the drag is the normal force, the lift an axial thrust: C_A = -C_L, C_N = C_D.
  const AeroCoefficients ninety = from_lift_drag(0.5, 1.0, 0.1, 90.0 * deg);
  EXPECT_NEAR(ninety.ca, -1.0, tol);
  EXPECT_NEAR(ninety.cn, 0.5, tol);
}

TEST(LiftDragAxialNormal, ConversionsAreInverse) {
  for (const double alpha : {-170.0, -45.0, 0.0, 7.5, 60.0, 90.0, 135.0}) {
    const AeroCoefficients ld = from_lift_drag(0.31, -0.42, 0.05, alpha * deg);
    const AeroCoefficients an = from_axial_normal(ld.ca, ld.cn, ld.cy, alpha * deg);
    EXPECT_NEAR(an.cd, 0.31, tol);
    EXPECT_NEAR(an.cl, -0.42, tol);
    EXPECT_NEAR(an.ca, ld.ca, 0.0);
    EXPECT_NEAR(an.cn, ld.cn, 0.0);
  }
}

TEST(AerodynamicForces, ZeroAnglesPutDragOnMinusXAndLiftOnMinusZ) {
  const double q = 1000.0;  // Pa; q S = 2000 N
  const AeroForces f = aerodynamic_forces(constant_model(AeroForm::lift_drag, 0.3, 0.8, 0.05), at_mach(0.5), q, 0.0);
  expect_vec_near(f.force_B_N, Vec3(-600.0, 100.0, -1600.0), 1e-12);
  EXPECT_NEAR(f.drag_N, 600.0, 1e-12);
  EXPECT_NEAR(f.lift_N, 1600.0, 1e-12);
  EXPECT_NEAR(f.side_N, 100.0, 1e-12);
  EXPECT_NEAR(f.coefficients.ca, 0.3, tol);
  EXPECT_NEAR(f.coefficients.cn, 0.8, tol);
}

TEST(AerodynamicForces, HandCasesAtNinetyAndOneEightyDegrees) {
  const double q = 500.0;  // q S = 1000 N
  const AerodynamicsModel model = constant_model(AeroForm::lift_drag, 0.3, 0.8, 0.05);
  // alpha = 90 deg: the wind comes from below (V_A along +z_B); drag points to -z_B, lift to +x_B.
  expect_vec_near(aerodynamic_forces(model, at_mach(0.5), q, 90.0 * deg).force_B_N, Vec3(800.0, 50.0, -300.0), 1e-12);
  // alpha = 180 deg: flying tail first (V_A along -x_B); drag points to +x_B, lift to +z_B.
  expect_vec_near(aerodynamic_forces(model, at_mach(0.5), q, 180.0 * deg).force_B_N, Vec3(300.0, 50.0, 800.0), 1e-12);
  // The axial/normal form ignores alpha in the body force: F = q S (-C_A, C_Y, -C_N).
  const AerodynamicsModel axial = constant_model(AeroForm::axial_normal, 0.3, 0.8, 0.05);
  const AeroForces f = aerodynamic_forces(axial, at_mach(0.5), q, 90.0 * deg);
  expect_vec_near(f.force_B_N, Vec3(-300.0, 50.0, -800.0), 1e-12);
  EXPECT_NEAR(f.coefficients.cd, 0.8, tol);  // at 90 deg, C_D = C_N and C_L = -C_A
  EXPECT_NEAR(f.coefficients.cl, -0.3, tol);
}

TEST(AerodynamicForces, BothFormsGiveOneBodyForceForConsistentCoefficients) {
  const double q = 2.0e4, cd = 0.27, cl = 0.61, cy = -0.08;
  for (const double alpha : {-20.0, 0.0, 5.0, 33.0, 90.0, 150.0}) {
    const AeroCoefficients c = from_lift_drag(cd, cl, cy, alpha * deg);
    const AeroForces lift_drag =
        aerodynamic_forces(constant_model(AeroForm::lift_drag, cd, cl, cy), at_mach(2.0), q, alpha * deg);
    const AeroForces axial_normal =
        aerodynamic_forces(constant_model(AeroForm::axial_normal, c.ca, c.cn, cy), at_mach(2.0), q, alpha * deg);
    expect_vec_near(axial_normal.force_B_N, lift_drag.force_B_N, 1e-10);  // forces of order 1e4 N
    EXPECT_NEAR(axial_normal.drag_N, lift_drag.drag_N, 1e-10);
    EXPECT_NEAR(axial_normal.lift_N, lift_drag.lift_N, 1e-10);
  }
}

TEST(AerodynamicForces, WithoutSideslipTheForceIsTheWindAxesForceRotatedByCBA) {
  // Independent check through Eq. III-9: with beta = 0 and sigma = 0, drag is along -x_A, lift
  // along -z_A and side force along y_A = y_B, so F_B = C_BA (-D, Y, -L).
  const double q = 800.0;
  const AerodynamicsModel model = constant_model(AeroForm::lift_drag, 0.4, -0.3, 0.2);
  for (const double alpha : {-60.0, -5.0, 12.0, 75.0}) {
    math::AerodynamicAngles angles;
    angles.attack_rad = alpha * deg;
    const AeroForces f = aerodynamic_forces(model, at_mach(1.0), q, angles.attack_rad);
    const Vec3 expected = math::make_C_BA(angles) * Vec3(-f.drag_N, f.side_N, -f.lift_N);
    expect_vec_near(f.force_B_N, expected, 1e-12);
  }
}

TEST(AerodynamicForces, WithSideslipDragOpposesTheVelocityProjectionOnTheXzPlane) {
  // V_A,B = (200, -60, 90): alpha from Eq. VII-8. The manual's C_D acts against the projection
  // (200, 0, 90) and C_L along (90, 0, -200), both normalised; C_Y along y_B.
  const Vec3 v_rel_B(200.0, -60.0, 90.0);
  const math::AerodynamicAngles angles = math::attack_and_sideslip(v_rel_B);
  const double cd = 0.3, cl = 0.7, cy = 0.1, q = 1500.0, S = 2.0;
  const AeroForces f = aerodynamic_forces(constant_model(AeroForm::lift_drag, cd, cl, cy, S), at_mach(0.9), q,
                                          angles.attack_rad);
  const double n = std::hypot(200.0, 90.0);
  const Vec3 drag_dir = -Vec3(200.0, 0.0, 90.0) / n, lift_dir = Vec3(90.0, 0.0, -200.0) / n;
  expect_vec_near(f.force_B_N, q * S * (cd * drag_dir + cl * lift_dir + cy * Vec3::UnitY()), 1e-11);
  EXPECT_NEAR(f.force_B_N.dot(lift_dir), f.lift_N, 1e-11);
  EXPECT_NEAR(f.force_B_N.dot(drag_dir), f.drag_N, 1e-11);
}

// NESC case 6, SIM 05 at t = 30 s: q = 535.4599609375 lbf/ft^2 (written in single precision),
// S = 0.1963495 ft^2, C_D = 0.1; |aero_bodyForce| = 10.513729404 lbf (README: 10.51373).
class NescCannonball : public ::testing::Test {
 protected:
  static constexpr double q_lbf_ft2 = 535.4599609375;
  static constexpr double S_ft2 = 0.1963495;

  AeroForces forces_for(const Vec3& v_rel_B) const {
    AerodynamicsSettings s;
    s.form = AeroForm::lift_drag;
    s.reference_area_m2 = to_si(S_ft2, Dimension::area, UnitSystem::english);
    s.drag_or_axial = {constant_spec("CD_SPHERE", "MACH", 0.1)};
    Diagnostics diags;
    const AerodynamicsModel model = make_aerodynamics(s, diags).value();
    const double alpha = math::attack_and_sideslip(v_rel_B).attack_rad;
    const double q_Pa = to_si(q_lbf_ft2, Dimension::pressure, UnitSystem::english);
    return aerodynamic_forces(model, at_mach(0.8211921453475952), q_Pa, alpha);
  }
  static double lbf(double newtons) { return from_si(newtons, Dimension::force, UnitSystem::english); }
};

TEST_F(NescCannonball, DragIsQSCdAlongMinusVelocity) {
  // Falling straight down with body x North and z down (Euler angles 0): V_A,B = (0, 0, 864.01)
  // ft/s, alpha = 90 deg, beta = 0, so the drag is along -z_B.
  const Vec3 v_rel_B(0.0, 0.0, 864.0107593973764);
  const AeroForces f = forces_for(v_rel_B);
  const double magnitude_lbf = lbf(f.force_B_N.norm());
  EXPECT_NEAR(magnitude_lbf, 10.51373, 1e-5);  // the README's five decimals
  // SIM 05's own |F|: the single-precision q is good to 3e-5 lbf/ft^2, i.e. 6e-7 lbf of force.
  EXPECT_NEAR(magnitude_lbf, 10.513729404422053, 1e-6);
  EXPECT_NEAR(lbf(f.drag_N), magnitude_lbf, 1e-12);
  expect_vec_near(f.force_B_N.normalized(), -v_rel_B.normalized(), 1e-15);
}

TEST_F(NescCannonball, WithTheRecordedSideslipOnlyTheMagnitudeMatches) {
  // The NESC sphere keeps a fixed inertial attitude: at 30 s its roll is -0.1254 deg, so
  // V_A,B = (0, -0.04802, 864.0127) ft/s and beta = -5.6e-5 rad. NESC's drag is along -V_A, with
  // FAYB = +5.84e-4 lbf; POST's C_D opposes the x_B z_B projection of V_A, so FAYB = 0, and the
  // force direction differs from -V_A by |beta|. The magnitude q S C_D is the same.
  const Vec3 v_rel_B(0.0, -0.0480171317161695, 864.0127235414582);
  const AeroForces f = forces_for(v_rel_B);
  EXPECT_NEAR(lbf(f.force_B_N.norm()), 10.513729404422053, 1e-6);
  EXPECT_EQ(f.force_B_N.y(), 0.0);
  const double beta = math::attack_and_sideslip(v_rel_B).sideslip_rad;
  EXPECT_NEAR(std::acos(-f.force_B_N.normalized().dot(v_rel_B.normalized())), std::abs(beta), 1e-9);
}

TEST(AerodynamicForces, NoAerodynamicsIsNoForceWhateverTheValues) {
  AerodynamicsModel model;  // AERO = 'NONE'
  const AeroForces f = aerodynamic_forces(model, VariableValues{}, 1.0e4, 0.3);
  EXPECT_EQ(f.force_B_N, Vec3::Zero());
  EXPECT_EQ(f.drag_N, 0.0);
}

TEST(AerodynamicForces, CoefficientsFollowTheirTables) {
  // C_D(M) linear, C_L = C_L_alpha * alpha through a table in ALPHA: at M = 1.5 and alpha = 4 deg,
  // C_D = 0.2 + 0.05 * 1.5 = 0.275 and C_L = 2 * alpha.
  AerodynamicsSettings s;
  s.form = AeroForm::lift_drag;
  s.reference_area_m2 = 1.5;
  s.drag_or_axial = {constant_spec("CD_M", "MACH", 0.0)};
  s.drag_or_axial[0].breakpoints = {{0.0, 4.0}};
  s.drag_or_axial[0].values = {0.2, 0.4};
  s.lift_or_normal = {constant_spec("CL_A", "ALPHA", 0.0)};
  s.lift_or_normal[0].breakpoints = {{-0.5, 0.5}};
  s.lift_or_normal[0].values = {-1.0, 1.0};
  Diagnostics diags;
  const AerodynamicsModel model = make_aerodynamics(s, diags).value();
  VariableValues v = at_mach(1.5);
  v[kAlpha] = 4.0 * deg;
  const AeroForces f = aerodynamic_forces(model, v, 100.0, v[kAlpha]);
  EXPECT_NEAR(f.coefficients.cd, 0.275, tol);
  EXPECT_NEAR(f.coefficients.cl, 2.0 * 4.0 * deg, tol);
  EXPECT_EQ(f.coefficients.cy, 0.0);  // no CYT tables
  EXPECT_NEAR(f.drag_N, 150.0 * 0.275, 1e-12);
}

TEST(AerodynamicForces, ScaleFactorsMultiplyEachWholeCoefficientSum) {
  // CDSCL, CLSCL, CYSCL (LIFTDRAG) or CASCL, CNSCL, CYSCL (AXIALNORMAL) multiply the sums of
  // Eqs. V-15, V-16, here of two tables each: 1.5 (0.25 + 0.125), 0.75 (0.5 + 0.25), 2 x 0.0625,
  // exact in binary; the other form follows from the scaled coefficients by Eq. V-14.
  for (const AeroForm form : {AeroForm::lift_drag, AeroForm::axial_normal}) {
    SCOPED_TRACE(std::string(aero_form_name(form)));
    AerodynamicsSettings s;
    s.form = form;
    s.reference_area_m2 = 2.0;
    s.drag_or_axial = {constant_spec("C1A", "MACH", 0.25), constant_spec("C1B", "MACH", 0.125)};
    s.lift_or_normal = {constant_spec("C2A", "MACH", 0.5), constant_spec("C2B", "MACH", 0.25)};
    s.side = {constant_spec("C3", "MACH", 0.0625)};
    s.drag_or_axial_scale = 1.5;
    s.lift_or_normal_scale = 0.75;
    s.side_scale = 2.0;
    Diagnostics diags;
    const AerodynamicsModel model = make_aerodynamics(s, diags).value();
    const double alpha = 10.0 * deg, q = 1000.0;
    const AeroForces f = aerodynamic_forces(model, at_mach(0.8), q, alpha);
    const double first = 0.5625, second = 0.5625, cy = 0.125;
    const AeroCoefficients expected = form == AeroForm::lift_drag ? from_lift_drag(first, second, cy, alpha)
                                                                  : from_axial_normal(first, second, cy, alpha);
    EXPECT_EQ(form == AeroForm::lift_drag ? f.coefficients.cd : f.coefficients.ca, first);
    EXPECT_EQ(form == AeroForm::lift_drag ? f.coefficients.cl : f.coefficients.cn, second);
    EXPECT_EQ(f.coefficients.cy, cy);
    EXPECT_NEAR(f.coefficients.cd, expected.cd, tol);
    EXPECT_NEAR(f.coefficients.cl, expected.cl, tol);
    EXPECT_NEAR(f.coefficients.ca, expected.ca, tol);
    EXPECT_NEAR(f.coefficients.cn, expected.cn, tol);
    EXPECT_NEAR(f.drag_N, q * 2.0 * expected.cd, 1e-11);
    EXPECT_EQ(f.side_N, q * 2.0 * cy);
  }
}

// The relative wind's direction in body axes at angle of attack a and sideslip b (Eq. V-19).
Vec3 wind_B(double a, double b) { return {std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b)}; }

TEST(TotalAngleOfAttack, HandValuesOfEqV20) {
  EXPECT_NEAR(total_angle_of_attack_rad(wind_B(30.0 * deg, 0.0)), 30.0 * deg, tol);
  EXPECT_NEAR(total_angle_of_attack_rad(wind_B(0.0, -20.0 * deg)), 20.0 * deg, tol);
  EXPECT_NEAR(total_angle_of_attack_rad(wind_B(90.0 * deg, 40.0 * deg)), 90.0 * deg, tol);
  EXPECT_NEAR(total_angle_of_attack_rad(wind_B(180.0 * deg, 0.0)), 180.0 * deg, tol);
  EXPECT_NEAR(total_angle_of_attack_rad(wind_B(1e-9, 0.0)), 1e-9, 1e-24);  // where acos(cos a) would give 0
  // acos(cos a cos b) at a = 40, b = 25 deg: 46.0354... deg by hand
  EXPECT_NEAR(total_angle_of_attack_rad(wind_B(40.0 * deg, 25.0 * deg)),
              std::acos(std::cos(40.0 * deg) * std::cos(25.0 * deg)), tol);
}

TEST(TotalAngleOfAttack, IsTheAngleBetweenBodyXAndTheRelativeVelocity) {
  for (const Vec3& v : {Vec3(100.0, 20.0, -30.0), Vec3(-5.0, 1.0, 2.0), Vec3(3.0, -4.0, 12.0)})
    EXPECT_NEAR(total_angle_of_attack_rad(v), std::acos(v.x() / v.norm()), tol);
}

// Settings validation.

TEST(MakeAerodynamics, ReferenceAreaMustBePositiveUnlessNone) {
  AerodynamicsSettings s;
  s.form = AeroForm::lift_drag;
  Diagnostics diags;
  EXPECT_FALSE(make_aerodynamics(s, diags).has_value());
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].id, messages::aero_setting_invalid.id);
  EXPECT_EQ(diags.items()[0].message, "AERO = 'LIFTDRAG': SREF = 0 is invalid; it must be a finite number > 0");
  EXPECT_EQ(diags.items()[0].key_path, "SREF");

  s.form = AeroForm::none;
  s.drag_or_axial = {constant_spec("IGNORED", "NOT_A_VARIABLE", 1.0)};
  Diagnostics none;
  const std::optional<AerodynamicsModel> model = make_aerodynamics(s, none);
  ASSERT_TRUE(model.has_value());
  EXPECT_TRUE(none.empty());
  EXPECT_TRUE(model->drag_or_axial.empty());
}

TEST(MakeAerodynamics, ReportsEveryProblemWithTheFormsInputNames) {
  AerodynamicsSettings s;
  s.form = AeroForm::axial_normal;
  s.reference_area_m2 = 1.0;
  s.reference_length_m = -2.0;
  s.drag_or_axial = {constant_spec("CA0", "MACH", 0.3)};
  s.lift_or_normal = {constant_spec("CN0", "MAHC", 0.1)};
  s.side = {constant_spec("CY0", "BETAA", 0.1)};
  Diagnostics diags;
  EXPECT_FALSE(make_aerodynamics(s, diags).has_value());
  ASSERT_EQ(diags.items().size(), 3u);
  EXPECT_EQ(diags.items()[0].key_path, "LREF");
  EXPECT_EQ(diags.items()[1].key_path, "CNT(1) / $TABLE 'CN0' / ARGS(1)");
  EXPECT_EQ(diags.items()[2].key_path, "CYT(1) / $TABLE 'CY0' / ARGS(1)");
  EXPECT_EQ(aero_form_name(AeroForm::axial_normal), "AXIALNORMAL");
}

TEST(MakeAerodynamics, ScaleFactorsMustBePositiveAndAreNamedByTheForm) {
  // A dispersion may draw a scale factor <= 0; the model refuses it under the form's own name.
  AerodynamicsSettings s;
  s.form = AeroForm::axial_normal;
  s.reference_area_m2 = 1.0;
  s.lift_or_normal_scale = -0.1;
  s.side_scale = 0.0;
  Diagnostics diags;
  EXPECT_FALSE(make_aerodynamics(s, diags).has_value());
  ASSERT_EQ(diags.items().size(), 2u);
  EXPECT_EQ(diags.items()[0].message, "AERO = 'AXIALNORMAL': CNSCL = -0.1 is invalid; it must be a finite number > 0");
  EXPECT_EQ(diags.items()[1].key_path, "CYSCL");
  s.form = AeroForm::lift_drag;
  s.lift_or_normal_scale = 1.0;
  s.side_scale = 1.0;
  s.drag_or_axial_scale = std::numeric_limits<double>::infinity();
  Diagnostics infinite;
  EXPECT_FALSE(make_aerodynamics(s, infinite).has_value());
  ASSERT_EQ(infinite.items().size(), 1u);
  EXPECT_EQ(infinite.items()[0].key_path, "CDSCL");
}

}  // namespace
}  // namespace openpost::vehicle
