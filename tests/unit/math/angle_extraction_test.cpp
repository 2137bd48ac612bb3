// Attitude angles from matrices, Eqs. VII-8 to VII-10: extraction inverts construction.
//
// Away from the singular attitudes the angles come back to 1e-12 rad (atan2 of elements exact to
// a few ulp, divided by a cosine of at least 0.017). At and near +-90 deg for the middle angle the
// first and third angles are not unique, so there the rebuilt matrix is compared instead, to
// 1e-14 per element.

#include "openpost/math/angle_extraction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "openpost/math/frames.hpp"
#include "rotation_test_support.hpp"

namespace openpost::math {
namespace {

using test::angle_grid_rad;
using test::kDeg;
using test::max_abs_diff;

constexpr double kAngleTol = 1e-12;
constexpr double kMatrixTol = 1e-14;

// Third and first angles strictly inside (-180, 180]: the grid's -180 comes back as +180.
std::vector<double> open_grid() {
  std::vector<double> out;
  for (double a : angle_grid_rad())
    if (a > -std::numbers::pi) out.push_back(a);
  return out;
}

const std::vector<double> kRegularMiddle = {-89.0 * kDeg, -40.0 * kDeg, 0.0, 25.0 * kDeg, 89.0 * kDeg};
const std::vector<double> kSingularMiddle = {90.0 * kDeg, -90.0 * kDeg, 90.0 * kDeg - 1e-7, -90.0 * kDeg + 1e-9,
                                             90.0 * kDeg - 1e-4};

TEST(AngleExtraction, InertialEulerRoundTrip) {
  for (double roll : open_grid())
    for (double yaw : kRegularMiddle)
      for (double pitch : open_grid()) {
        const InertialEulerAngles a = inertial_euler_from_C_BL(make_C_BL(InertialEulerAngles{roll, yaw, pitch}));
        EXPECT_NEAR(a.roll_rad, roll, kAngleTol);
        EXPECT_NEAR(a.yaw_rad, yaw, kAngleTol);
        EXPECT_NEAR(a.pitch_rad, pitch, kAngleTol);
      }
}

TEST(AngleExtraction, RelativeEulerRoundTrip) {
  for (double yaw : open_grid())
    for (double pitch : kRegularMiddle)
      for (double roll : open_grid()) {
        const RelativeEulerAngles a = relative_euler_from_C_BG(make_C_BG({yaw, pitch, roll}));
        EXPECT_NEAR(a.yaw_rad, yaw, kAngleTol);
        EXPECT_NEAR(a.pitch_rad, pitch, kAngleTol);
        EXPECT_NEAR(a.roll_rad, roll, kAngleTol);
      }
}

TEST(AngleExtraction, AerodynamicRoundTrip) {
  for (double bank : open_grid())
    for (double beta : kRegularMiddle)
      for (double alpha : open_grid()) {
        const AerodynamicAngles a = aerodynamic_from_C_BA(make_C_BA({bank, beta, alpha}));
        EXPECT_NEAR(a.bank_rad, bank, kAngleTol);
        EXPECT_NEAR(a.sideslip_rad, beta, kAngleTol);
        EXPECT_NEAR(a.attack_rad, alpha, kAngleTol);
      }
}

TEST(AngleExtraction, SingularNeighbourhoodsRebuildTheMatrix) {
  for (double outer : open_grid())
    for (double middle : kSingularMiddle)
      for (double inner : {-150.0 * kDeg, 0.0, 33.0 * kDeg}) {
        const Mat3 C_BL = make_C_BL(InertialEulerAngles{outer, middle, inner});
        EXPECT_LT(max_abs_diff(make_C_BL(inertial_euler_from_C_BL(C_BL)), C_BL), kMatrixTol);
        const Mat3 C_BG = make_C_BG({outer, middle, inner});
        EXPECT_LT(max_abs_diff(make_C_BG(relative_euler_from_C_BG(C_BG)), C_BG), kMatrixTol);
        const Mat3 C_BA = make_C_BA({outer, middle, inner});
        EXPECT_LT(max_abs_diff(make_C_BA(aerodynamic_from_C_BA(C_BA)), C_BA), kMatrixTol);
      }
}

TEST(AngleExtraction, AerodynamicAnglesFromAttitudeAndVelocity) {
  // Eq. VII-8: fly with known aerodynamic angles relative to a velocity at (Az_A, gamma_A), so
  // [GB] = [AB][GA]; the attitude and the velocity direction give the angles back, and the body
  // components of the velocity give the same alpha and beta.
  const AerodynamicAngles truth{-25.0 * kDeg, 4.0 * kDeg, 14.0 * kDeg};
  const double az = 123.0 * kDeg, gamma = -7.0 * kDeg;
  const Mat3 C_BG = make_C_BA(truth) * make_C_AG(az, gamma);
  const AerodynamicAngles a = aerodynamic_from_attitude(C_BG, az, gamma);
  EXPECT_NEAR(a.bank_rad, truth.bank_rad, kAngleTol);
  EXPECT_NEAR(a.sideslip_rad, truth.sideslip_rad, kAngleTol);
  EXPECT_NEAR(a.attack_rad, truth.attack_rad, kAngleTol);

  const Vec3 v_rel_G = 2500.0 * (make_C_AG(az, gamma).transpose() * Vec3::UnitX());
  const AerodynamicAngles from_velocity = attack_and_sideslip(C_BG * v_rel_G);
  EXPECT_NEAR(from_velocity.attack_rad, truth.attack_rad, kAngleTol);
  EXPECT_NEAR(from_velocity.sideslip_rad, truth.sideslip_rad, kAngleTol);
}

TEST(AngleExtraction, InertialAndRelativePathsDescribeOneBody) {
  // [IB] = [LB][IL] = [GB][IG]: a body given by relative Euler angles, re-expressed as inertial
  // Euler angles from [LB] = [GB][IG][IL]^T, rebuilds the same [IB] through Eq. III-5.
  const Mat3 C_GI = make_C_GI(40.0 * kDeg, 15.0 * kDeg);
  const Mat3 C_LI = make_C_LI(40.2 * kDeg, 15.0 * kDeg, 80.0 * kDeg);
  const Mat3 C_BI = make_C_BG({75.0 * kDeg, 60.0 * kDeg, -10.0 * kDeg}) * C_GI;
  const InertialEulerAngles euler = inertial_euler_from_C_BL(C_BI * C_LI.transpose());
  EXPECT_LT(max_abs_diff(make_C_BL(euler) * C_LI, C_BI), kMatrixTol * 4);
}

}  // namespace
}  // namespace openpost::math
