// The attitude each angle set puts the body in (Eqs. III-2 to III-9), and the body rates of rate
// steering.
#include <gtest/gtest.h>

#include "openpost/guidance/steering.hpp"
#include "openpost/math/angle_extraction.hpp"
#include "openpost/math/frames.hpp"

namespace openpost::guidance {
namespace {

constexpr double kTight = 1e-14;  // a few products of unit-norm matrices: rounding only

ReferenceFrames frames() {
  return {.C_LI = math::make_C_LI(0.4, -1.2, 1.5), .C_GI = math::make_C_GI(0.3, 2.0), .C_AG = math::make_C_AG(1.1, 0.2)};
}

TEST(AngularSteering, EachSetMeasuresItsAnglesFromItsFrame) {
  const ReferenceFrames f = frames();
  const std::array<double, 3> angles{0.1, -0.2, 0.7};
  // Inertial Euler (roll, yaw, pitch) from L: [LB] = C_BI [IL]^T gives the angles back (Eq. VII-9).
  const math::InertialEulerAngles inertial =
      math::inertial_euler_from_C_BL(attitude_C_BI(AngleSet::inertial_euler, angles, f) * f.C_LI.transpose());
  EXPECT_NEAR(inertial.roll_rad, 0.1, kTight);
  EXPECT_NEAR(inertial.yaw_rad, -0.2, kTight);
  EXPECT_NEAR(inertial.pitch_rad, 0.7, kTight);
  // Relative Euler (yaw, pitch, roll) from G (Eq. VII-10).
  const math::RelativeEulerAngles relative =
      math::relative_euler_from_C_BG(attitude_C_BI(AngleSet::relative_euler, angles, f) * f.C_GI.transpose());
  EXPECT_NEAR(relative.yaw_rad, 0.1, kTight);
  EXPECT_NEAR(relative.pitch_rad, -0.2, kTight);
  EXPECT_NEAR(relative.roll_rad, 0.7, kTight);
  // Aerodynamic (alpha, beta, bank) from the velocity system A.
  const math::AerodynamicAngles aero = math::aerodynamic_from_C_BA(
      attitude_C_BI(AngleSet::aerodynamic, angles, f) * (f.C_AG * f.C_GI).transpose());
  EXPECT_NEAR(aero.attack_rad, 0.1, kTight);
  EXPECT_NEAR(aero.sideslip_rad, -0.2, kTight);
  EXPECT_NEAR(aero.bank_rad, 0.7, kTight);
}

TEST(AngularSteering, SeparateChannelsEachFollowTheirOwnLaw) {
  // Pitch by a polynomial in TDURP (0.1 + 0.02 t), yaw constant, roll by feedback on ALTITO.
  AngularSteering steering{.set = AngleSet::inertial_euler, .channels = {}, .constant_angles = {}};
  steering.channels[0] = FeedbackLaw{.nominal_rad = 0.0, .function = variable_id("ALTITO"), .function_rate = {},
                                     .desired = 1000.0, .desired_rate = 0.0, .displacement_gain = 1e-4,
                                     .rate_gain = 0.0};
  steering.channels[1] = PolynomialLaw{.argument = variable_id("TDURP"), .coefficients = {0.3, 0.0, 0.0, 0.0}};
  steering.channels[2] = PolynomialLaw{.argument = variable_id("TDURP"), .coefficients = {0.1, 0.02, 0.0, 0.0}};
  VariableValues values;
  values[variable_id("TDURP")] = 5.0;
  values[variable_id("ALTITO")] = 1500.0;
  const std::array<double, 3> angles = commanded_angles(steering, values);
  EXPECT_NEAR(angles[0], 0.05, 1e-16);  // 1e-4 x 500
  EXPECT_EQ(angles[1], 0.3);
  EXPECT_NEAR(angles[2], 0.2, 1e-16);
}

TEST(RateSteering, BodyRatesAreTheirPolynomials) {
  RateSteering steering;
  steering.body_rates[0] = PolynomialLaw{.argument = variable_id("TDURP"), .coefficients = {0.01, 0.0, 0.0, 0.0}};
  steering.body_rates[1] = PolynomialLaw{.argument = variable_id("TDURP"), .coefficients = {0.0, -0.002, 0.0, 0.0}};
  steering.body_rates[2] = PolynomialLaw{.argument = variable_id("MACH"), .coefficients = {0.0, 0.0, 0.001, 0.0}};
  VariableValues values;
  values[variable_id("TDURP")] = 10.0;
  values[variable_id("MACH")] = 3.0;
  const Vec3 rates = commanded_body_rates(steering, values);
  EXPECT_EQ(rates.x(), 0.01);
  EXPECT_NEAR(rates.y(), -0.02, 1e-17);
  EXPECT_NEAR(rates.z(), 0.009, 1e-17);
}

}  // namespace
}  // namespace openpost::guidance

namespace openpost::guidance {
namespace {

// A channel held constant keeps its angle's cosine and sine (remember_constant_angles): the
// attitude is bit for bit the one computed from the angles, and an angle other than the
// remembered one (a law changed afterwards, a solved control) is computed afresh, not reused.
TEST(AngularSteering, RememberedConstantAnglesGiveTheSameAttitudeBitForBit) {
  const ReferenceFrames f = frames();
  AngularSteering steering{.set = AngleSet::relative_euler, .channels = {}, .constant_angles = {}};
  steering.channels[0] = PolynomialLaw{.argument = variable_id("TDURP"), .coefficients = {1.5707963267948966, 0, 0, 0}};
  steering.channels[1] = PolynomialLaw{.argument = variable_id("TDURP"), .coefficients = {1.2, -0.01, 0, 0}};
  steering.channels[2] = PolynomialLaw{.argument = variable_id("TDURP"), .coefficients = {0.3, 0, 0, 0}};
  remember_constant_angles(steering);
  ASSERT_TRUE(steering.constant_angles[0].has_value());
  EXPECT_FALSE(steering.constant_angles[1].has_value());  // a pitch-over is not constant
  ASSERT_TRUE(steering.constant_angles[2].has_value());
  for (const std::array<double, 3> angles : {std::array<double, 3>{1.5707963267948966, 1.1, 0.3},
                                             std::array<double, 3>{1.0, 1.1, -0.3}}) {
    const Mat3 remembered = attitude_C_BI(steering, angles, f);
    const Mat3 computed = attitude_C_BI(AngleSet::relative_euler, angles, f);
    for (Eigen::Index i = 0; i < 9; ++i) EXPECT_EQ(remembered(i), computed(i)) << i;
  }
}

}  // namespace
}  // namespace openpost::guidance
