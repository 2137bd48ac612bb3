// The kinematics of rate steering options 2 to 9 (Eqs. V-46 to V-61): the angle-rate axes against
// finite differences of the direction-cosine matrices, each option against the manual's closed
// form (Eqs. V-48 to V-53), and the frames' rotation rates against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "openpost/core/diagnostic.hpp"
#include "openpost/guidance/rate_kinematics.hpp"
#include "openpost/math/frames.hpp"

namespace openpost::guidance {
namespace {

// The angular velocity w of frame B relative to frame A from C_BA(t): [w x] = -C_dot C^T (in B),
// by central differences of step h around t = 0.
template <typename F>
Vec3 rate_by_differences(F C_of_t, double h) {
  const Mat3 C = C_of_t(0.0);
  const Mat3 W = -(C_of_t(h) - C_of_t(-h)) / (2.0 * h) * C.transpose();
  return {W(2, 1), W(0, 2), W(1, 0)};
}

// Central differences with h = 1e-4 err by ~h^2 |third derivative| ~ 1e-8 relative; rounding adds
// 1e-16 / h ~ 1e-12.
constexpr double kDifference = 1e-7;

TEST(RateKinematics, AerodynamicAngleRateAxesAreTheDerivativeOfTheDirectionCosines) {
  const math::AerodynamicAngles angles{.bank_rad = 0.7, .sideslip_rad = -0.2, .attack_rad = 0.4};
  const Vec3 rates(0.03, -0.05, 0.11);  // alpha, beta, bank rates
  const Vec3 omega = rate_by_differences(
      [&](double t) {
        return math::make_C_BA({.bank_rad = angles.bank_rad + rates.z() * t,
                                .sideslip_rad = angles.sideslip_rad + rates.y() * t,
                                .attack_rad = angles.attack_rad + rates.x() * t});
      },
      1e-4);
  const RateKinematics k = aerodynamic_rate_kinematics(angles, Vec3::Zero());
  EXPECT_LT((k.angle_rate_axes * rates - omega).norm(), kDifference);
}

TEST(RateKinematics, RelativeEulerAngleRateAxesAreTheDerivativeOfTheDirectionCosines) {
  const math::RelativeEulerAngles angles{.yaw_rad = 1.2, .pitch_rad = 0.5, .roll_rad = -0.3};
  const Vec3 rates(0.02, -0.07, 0.09);  // yaw, pitch, roll rates
  const Vec3 omega = rate_by_differences(
      [&](double t) {
        return math::make_C_BG({.yaw_rad = angles.yaw_rad + rates.x() * t, .pitch_rad = angles.pitch_rad + rates.y() * t,
                                .roll_rad = angles.roll_rad + rates.z() * t});
      },
      1e-4);
  const RateKinematics k = relative_rate_kinematics(angles, Vec3::Zero());
  EXPECT_LT((k.angle_rate_axes * rates - omega).norm(), kDifference);
}

// The manual's closed forms, with a the reference rate and d = x_A in B (Eqs. V-47 to V-53).
struct Manual {
  double alpha, beta;
  Vec3 a, d;
  Manual(double alpha_rad, double beta_rad, const Vec3& reference)
      : alpha(alpha_rad), beta(beta_rad), a(reference),
        d(std::cos(alpha_rad) * std::cos(beta_rad), std::sin(beta_rad), std::sin(alpha_rad) * std::cos(beta_rad)) {}
  [[nodiscard]] double omega_x_from_bank_and_omega_z(double bank_dot, double wz) const {  // V-48
    return a.x() + d.x() * bank_dot + std::tan(alpha) * (a.z() + d.z() * bank_dot - wz);
  }
  [[nodiscard]] double bank_dot_from_omega_x_and_z(double wx, double wz) const {  // inside V-49
    return ((wx - a.x()) + (wz - a.z()) * std::tan(alpha)) / (d.x() + d.z() * std::tan(alpha));
  }
};

TEST(RateKinematics, EachAerodynamicOptionIsTheManualsClosedForm) {
  const double alpha = 0.35, beta = 0.12;
  const Vec3 a(0.004, -0.002, 0.001);
  const Manual m(alpha, beta, a);
  const RateKinematics k = aerodynamic_rate_kinematics({.bank_rad = 0.8, .sideslip_rad = beta, .attack_rad = alpha}, a);
  const double wx = 0.05, wy = -0.03, wz = 0.02, alpha_dot = 0.01, beta_dot = -0.015, bank_dot = 0.04;
  const Vec3 w(wx, wy, wz), angles(alpha_dot, beta_dot, bank_dot);
  const double sa = std::sin(alpha), ca = std::cos(alpha);
  constexpr double kExact = 1e-15;  // a few products of O(1) numbers
  // Option 2, Eq. V-47.
  Vec3 r = option_body_rates(2, w, angles, k);
  EXPECT_NEAR(r.x(), a.x() + m.d.x() * bank_dot + sa * beta_dot, kExact);
  EXPECT_NEAR(r.y(), a.y() + m.d.y() * bank_dot + alpha_dot, kExact);
  EXPECT_NEAR(r.z(), a.z() + m.d.z() * bank_dot - ca * beta_dot, kExact);
  // Option 3 (bank_dot, omega_y, omega_z), Eq. V-48.
  r = option_body_rates(3, w, angles, k);
  EXPECT_NEAR(r.x(), m.omega_x_from_bank_and_omega_z(bank_dot, wz), kExact);
  EXPECT_EQ(r.y(), wy);
  EXPECT_EQ(r.z(), wz);
  // Option 4 (omega_x, alpha_dot, omega_z), Eq. V-49.
  r = option_body_rates(4, w, angles, k);
  EXPECT_NEAR(r.y(), a.y() + alpha_dot + m.d.y() * m.bank_dot_from_omega_x_and_z(wx, wz), kExact);
  EXPECT_NEAR(r.x(), wx, kExact);
  EXPECT_NEAR(r.z(), wz, kExact);
  // Option 5 (omega_x, omega_y, beta_dot), Eq. V-50.
  r = option_body_rates(5, w, angles, k);
  EXPECT_NEAR(r.z(), a.z() - ca * beta_dot + m.d.z() / m.d.x() * (wx - a.x() - sa * beta_dot), kExact);
  // Option 6 (bank_dot, alpha_dot, omega_z), Eq. V-51.
  r = option_body_rates(6, w, angles, k);
  EXPECT_NEAR(r.x(), m.omega_x_from_bank_and_omega_z(bank_dot, wz), kExact);
  EXPECT_NEAR(r.y(), a.y() + m.d.y() * bank_dot + alpha_dot, kExact);
  // Option 7 (omega_x, alpha_dot, beta_dot), Eq. V-52.
  r = option_body_rates(7, w, angles, k);
  const double bank_dot_7 = (wx - a.x() - sa * beta_dot) / m.d.x();
  EXPECT_NEAR(r.y(), a.y() + alpha_dot + m.d.y() * bank_dot_7, kExact);
  EXPECT_NEAR(r.z(), a.z() - ca * beta_dot + m.d.z() * bank_dot_7, kExact);
  // Option 8 (bank_dot, omega_y, beta_dot), Eq. V-53.
  r = option_body_rates(8, w, angles, k);
  EXPECT_NEAR(r.x(), a.x() + m.d.x() * bank_dot + sa * beta_dot, kExact);
  EXPECT_NEAR(r.z(), a.z() + m.d.z() * bank_dot - ca * beta_dot, kExact);
  EXPECT_NEAR(r.y(), wy, kExact);
}

TEST(RateKinematics, RelativeEulerOptionIsEquationV54) {
  const double yaw = 0.3, pitch = 0.6, roll = -0.4;
  const Vec3 a(0.001, 0.002, -0.003);
  const RateKinematics k = relative_rate_kinematics({.yaw_rad = yaw, .pitch_rad = pitch, .roll_rad = roll}, a);
  const Vec3 rates(0.02, -0.01, 0.05);  // yaw, pitch, roll rates
  const Vec3 r = option_body_rates(9, Vec3::Zero(), rates, k);
  const double sq = std::sin(pitch), cq = std::cos(pitch), sf = std::sin(roll), cf = std::cos(roll);
  EXPECT_NEAR(r.x(), a.x() + rates.z() - sq * rates.x(), 1e-15);
  EXPECT_NEAR(r.y(), a.y() + cf * rates.y() + sf * cq * rates.x(), 1e-15);
  EXPECT_NEAR(r.z(), a.z() + cf * cq * rates.x() - sf * rates.y(), 1e-15);
}

TEST(RateKinematics, AnOptionThatDividesByZeroIsRefused) {
  // alpha = 90 deg, beta = 0: d = (0, 0, 1), d_1 = 0, and Eq. V-50 divides by it.
  const RateKinematics k = aerodynamic_rate_kinematics({.bank_rad = 0.0, .sideslip_rad = 0.0, .attack_rad = std::numbers::pi / 2.0},
                                                       Vec3::Zero());
  try {
    (void)option_body_rates(5, Vec3(0.1, 0.0, 0.0), Vec3::Zero(), k);
    ADD_FAILURE() << "no error";
  } catch (const DiagnosticError& e) {
    EXPECT_EQ(e.diagnostic().id, "GUIDANCE_RATE_OPTION_SINGULAR");
  }
}

TEST(RateKinematics, GeographicFrameRateIsTheDerivativeOfItsDirectionCosines) {
  const Vec3 r(4.0e6, 3.0e6, 3.5e6), v(-2000.0, 5000.0, 3000.0);
  const Vec3 omega_G = rate_by_differences([&](double t) { return math::make_C_GI(r + v * t); }, 1e-2);
  const Vec3 exact = geographic_frame_rate_G(r, v, math::make_C_GI(r));
  EXPECT_LT((exact - omega_G).norm(), 1e-9 * exact.norm());  // h = 0.01 s on a 1e3 s time scale
}

TEST(RateKinematics, VelocityFrameRateIsTheDerivativeOfItsDirectionCosines) {
  const Vec3 v_G(3000.0, 1500.0, -400.0), v_dot_G(-2.0, 5.0, 8.0);
  const auto C_AG = [&](double t) {
    const Vec3 v = v_G + v_dot_G * t;
    return math::make_C_AG(std::atan2(v.y(), v.x()), std::atan2(-v.z(), std::hypot(v.x(), v.y())));
  };
  const Vec3 omega_A = rate_by_differences(C_AG, 1e-2);
  const Vec3 exact = velocity_frame_rate_A(v_G, v_dot_G);
  EXPECT_LT((exact - omega_A).norm(), 1e-9 * exact.norm());
}

}  // namespace
}  // namespace openpost::guidance
