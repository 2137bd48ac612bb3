// Frame transformations of manual Section III (Eqs. III-2 and III-5 to III-12).
//
// Each written-out matrix is checked against (a) the product of elementary rotations that the
// manual's frame definitions describe, built independently with Eigen's AngleAxis, (b)
// orthonormality, and (c) hand-worked cases from the frame definitions. Tolerance 1e-14: the
// matrices are products of a few sines and cosines, exact to a few ulp of 1.

#include "openpost/math/frames.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "rotation_test_support.hpp"

namespace openpost::math {
namespace {

using test::angle_grid_rad;
using test::kDeg;
using test::max_abs_diff;
using test::passive_x;
using test::passive_y;
using test::passive_z;

constexpr double kTol = 1e-14;
constexpr double kHalfPi = std::numbers::pi / 2.0;

void expect_proper_rotation(const Mat3& C) {
  EXPECT_LT(max_abs_diff(C * C.transpose(), Mat3::Identity()), kTol);
  EXPECT_NEAR(C.determinant(), 1.0, kTol);
}

TEST(Frames, ElementaryRotationsArePassive) {
  for (double a : angle_grid_rad()) {
    EXPECT_LT(max_abs_diff(elementary_rotation(Axis::x, a), passive_x(a)), kTol);
    EXPECT_LT(max_abs_diff(elementary_rotation(Axis::y, a), passive_y(a)), kTol);
    EXPECT_LT(max_abs_diff(elementary_rotation(Axis::z, a), passive_z(a)), kTol);
  }
}

TEST(Frames, InertialToLaunchIsLongitudeLatitudeAzimuthSequence) {
  // x_L up the radius at (lat, lon), z_L horizontal along the azimuth (fig. III-2):
  // turn by the longitude about z, by -lat about y (x now radial), by -Az about x.
  for (double lat : {-80.0 * kDeg, -20.0 * kDeg, 0.0, 28.5 * kDeg, 89.0 * kDeg})
    for (double lon : angle_grid_rad())
      for (double az : {0.0, 35.0 * kDeg, 90.0 * kDeg, -120.0 * kDeg}) {
        const Mat3 C = make_C_LI(lat, lon, az);
        expect_proper_rotation(C);
        EXPECT_LT(max_abs_diff(C, passive_x(-az) * passive_y(-lat) * passive_z(lon)), kTol);
      }
}

TEST(Frames, InertialToLaunchHandCase) {
  // On the equator at zero longitude, launching due East: x_L = x_I, z_L = y_I (East),
  // y_L = z_L x x_L = -z_I (South).
  const Mat3 C = make_C_LI(0.0, 0.0, 90.0 * kDeg);
  EXPECT_LT((C * Vec3::UnitX() - Vec3::UnitX()).norm(), kTol);
  EXPECT_LT((C * Vec3::UnitY() - Vec3::UnitZ()).norm(), kTol);
  EXPECT_LT((C * Vec3::UnitZ() + Vec3::UnitY()).norm(), kTol);
}

TEST(Frames, InertialToGeographicIsNorthEastDown) {
  for (double lat : {-89.0 * kDeg, -45.0 * kDeg, 0.0, 10.0 * kDeg, 60.0 * kDeg})
    for (double lon : angle_grid_rad()) {
      const Mat3 C = make_C_GI(lat, lon);
      expect_proper_rotation(C);
      EXPECT_LT(max_abs_diff(C, passive_y(-lat - kHalfPi) * passive_z(lon)), kTol);
      // The radius vector points straight up: along -z_G.
      const Vec3 radial_I(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
      EXPECT_LT((C * radial_I + Vec3::UnitZ()).norm(), kTol);
    }
  // At (0, 0): North is z_I, East is y_I.
  const Mat3 C = make_C_GI(0.0, 0.0);
  EXPECT_LT((C * Vec3::UnitZ() - Vec3::UnitX()).norm(), kTol);
  EXPECT_LT((C * Vec3::UnitY() - Vec3::UnitY()).norm(), kTol);
}

TEST(Frames, GeographicFrameFromThePositionItself) {
  for (double lat : {-89.0 * kDeg, -45.0 * kDeg, 0.0, 10.0 * kDeg, 60.0 * kDeg})
    for (double lon : angle_grid_rad()) {
      const Vec3 r_I = 6.4e6 * Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
      EXPECT_LT(max_abs_diff(make_C_GI(r_I), make_C_GI(lat, lon)), 4 * kTol);
    }
  // Over the north pole the longitude is taken as 0: North is -x_I, down is -z_I.
  const Mat3 C = make_C_GI(Vec3(0.0, 0.0, 7e6));
  EXPECT_LT(max_abs_diff(C, make_C_GI(kHalfPi, 0.0)), kTol);
}

TEST(Frames, GeographicToBodyIsYawPitchRoll) {
  for (double yaw : angle_grid_rad())
    for (double pitch : {-89.0 * kDeg, -30.0 * kDeg, 0.0, 45.0 * kDeg, 90.0 * kDeg})
      for (double roll : {-170.0 * kDeg, 0.0, 15.0 * kDeg}) {
        const Mat3 C = make_C_BG({yaw, pitch, roll});
        expect_proper_rotation(C);
        EXPECT_LT(max_abs_diff(C, passive_x(roll) * passive_y(pitch) * passive_z(yaw)), kTol);
      }
  // Pitch 90 deg: the nose points up, x_B = -z_G.
  EXPECT_LT((make_C_BG({0.0, kHalfPi, 0.0}).transpose() * Vec3::UnitX() + Vec3::UnitZ()).norm(), kTol);
}

TEST(Frames, GeographicToVelocitySystemIsAzimuthThenFlightPath) {
  for (double az : angle_grid_rad())
    for (double gamma : {-89.0 * kDeg, -5.0 * kDeg, 0.0, 30.0 * kDeg, 90.0 * kDeg}) {
      const Mat3 C = make_C_AG(az, gamma);
      expect_proper_rotation(C);
      EXPECT_LT(max_abs_diff(C, passive_y(gamma) * passive_z(az)), kTol);
    }
  // Climbing at 30 deg heading East: x_A = (0, cos 30, -sin 30) in G (z is down).
  const Vec3 x_A_in_G = make_C_AG(90.0 * kDeg, 30.0 * kDeg).transpose() * Vec3::UnitX();
  EXPECT_LT((x_A_in_G - Vec3(0.0, std::cos(30.0 * kDeg), -std::sin(30.0 * kDeg))).norm(), kTol);
}

TEST(Frames, VelocitySystemToBodyIsBankSideslipAttack) {
  for (double bank : angle_grid_rad())
    for (double beta : {-60.0 * kDeg, 0.0, 5.0 * kDeg, 89.0 * kDeg})
      for (double alpha : {-30.0 * kDeg, 0.0, 10.0 * kDeg, 170.0 * kDeg}) {
        const Mat3 C = make_C_BA({bank, beta, alpha});
        expect_proper_rotation(C);
        EXPECT_LT(max_abs_diff(C, passive_y(alpha) * passive_z(-beta) * passive_x(bank)), kTol);
      }
  // Nose up by alpha: the relative wind has body components (cos a, 0, sin a).
  const double a = 10.0 * kDeg;
  EXPECT_LT((make_C_BA({0.0, 0.0, a}) * Vec3::UnitX() - Vec3(std::cos(a), 0.0, std::sin(a))).norm(), kTol);
  // Positive sideslip is nose-left: the wind comes from the right, +y_B.
  const double b = 4.0 * kDeg;
  EXPECT_GT((make_C_BA({0.0, b, 0.0}) * Vec3::UnitX()).y(), 0.0);
}

TEST(Frames, LaunchToBodyIsRollYawPitch) {
  for (double roll : angle_grid_rad())
    for (double yaw : {-89.0 * kDeg, 0.0, 20.0 * kDeg, 90.0 * kDeg})
      for (double pitch : {-45.0 * kDeg, 0.0, 80.0 * kDeg}) {
        const Mat3 C = make_C_BL({roll, yaw, pitch});
        expect_proper_rotation(C);
        EXPECT_LT(max_abs_diff(C, passive_y(pitch) * passive_z(yaw) * passive_x(roll)), kTol);
      }
}

TEST(Frames, PlanetRotationAndConstantFrames) {
  const double omega = 7.29211585e-5;  // rad/s, any rate will do
  const double t = 1000.0;
  const Mat3 C_EI = make_C_EI(omega, t);
  expect_proper_rotation(C_EI);
  EXPECT_LT(max_abs_diff(C_EI, passive_z(omega * t)), kTol);
  // A quarter turn later the Greenwich meridian lies along y_I, so x_I is -y_E.
  EXPECT_LT((make_C_EI(1.0, kHalfPi) * Vec3::UnitX() + Vec3::UnitY()).norm(), kTol);

  const Mat3 C_BR = make_C_BR();
  expect_proper_rotation(C_BR);
  EXPECT_LT(max_abs_diff(C_BR * C_BR, Mat3::Identity()), kTol);  // its own inverse
  EXPECT_LT((C_BR * Vec3::UnitX() + Vec3::UnitX()).norm(), kTol);   // x_R is aft

  const Mat3 C_MI = make_C_MI(0.3);
  expect_proper_rotation(C_MI);
  EXPECT_LT(max_abs_diff(C_MI, passive_z(0.3)), kTol);
}

}  // namespace
}  // namespace openpost::math
