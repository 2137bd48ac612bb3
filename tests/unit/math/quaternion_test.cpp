// The attitude quaternion: Eqs. III-3, III-4 and V-40 to V-44.

#include "openpost/math/quaternion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "openpost/math/frames.hpp"
#include "rotation_test_support.hpp"

namespace openpost::math {
namespace {

using test::angle_grid_rad;
using test::kDeg;
using test::max_abs_diff;

constexpr double kTol = 1e-14;  // a few ulp of the unit-size matrix elements

Mat3 skew(const Vec3& w) {
  Mat3 S;
  S << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return S;
}

TEST(Quaternion, EulerQuaternionGivesTheEulerMatrix) {
  // Eq. V-42 composed by the Hamilton product, through Eq. III-4, equals Eq. III-5.
  for (double roll : angle_grid_rad())
    for (double yaw : {-90.0 * kDeg, -33.0 * kDeg, 0.0, 61.0 * kDeg, 90.0 * kDeg})
      for (double pitch : angle_grid_rad()) {
        const InertialEulerAngles angles{roll, yaw, pitch};
        const Quaternion q = quaternion_from_inertial_euler(angles);
        EXPECT_NEAR(norm(q), 1.0, kTol);
        EXPECT_LT(max_abs_diff(make_C_BL(q), make_C_BL(angles)), 2 * kTol);
      }
}

TEST(Quaternion, ProductComposesRotationsInOrder) {
  // The DCM of a * b is C(b) C(a): a is the first rotation.
  const Quaternion a = axis_quaternion(Axis::x, 0.4);
  const Quaternion b = axis_quaternion(Axis::y, -1.1);
  EXPECT_LT(max_abs_diff(make_C_BL(a * b), make_C_BL(b) * make_C_BL(a)), kTol);
  EXPECT_LT(max_abs_diff(make_C_BL(axis_quaternion(Axis::z, 0.7)), elementary_rotation(Axis::z, 0.7)), kTol);
}

TEST(Quaternion, FromMatrixInvertsEveryBranch) {
  // Rotations near 180 deg about each axis drive Shepperd's method through all four branches.
  for (double roll : angle_grid_rad())
    for (double yaw : {-89.0 * kDeg, 0.0, 45.0 * kDeg})
      for (double pitch : angle_grid_rad()) {
        const Mat3 C = make_C_BL(InertialEulerAngles{roll, yaw, pitch});
        const Quaternion q = quaternion_from_C_BL(C);
        EXPECT_GE(q.e0, 0.0);
        EXPECT_NEAR(norm(q), 1.0, 4 * kTol);
        EXPECT_LT(max_abs_diff(make_C_BL(q), C), 8 * kTol);
      }
  for (Axis axis : {Axis::x, Axis::y, Axis::z}) {
    const Mat3 C = elementary_rotation(axis, 179.9 * kDeg);
    EXPECT_LT(max_abs_diff(make_C_BL(quaternion_from_C_BL(C)), C), 8 * kTol);
  }
}

TEST(Quaternion, MatrixNormalizesItsQuaternion) {
  const Quaternion q = quaternion_from_inertial_euler({0.3, -0.2, 1.0});
  const Quaternion scaled{2.0 * q.e0, 2.0 * q.e1, 2.0 * q.e2, 2.0 * q.e3};
  EXPECT_LT(max_abs_diff(make_C_BL(scaled), make_C_BL(q)), kTol);
}

TEST(Quaternion, RateMatchesMatrixKinematics) {
  // Eq. III-3 must make d[LB]/dt = -[omega x][LB] (body rates in body axes). Central difference
  // with h = 1e-5 s: truncation error ~ h^2 |omega|^3 ~ 1e-10, round-off ~ 1e-16/h ~ 1e-11.
  const Quaternion q = quaternion_from_inertial_euler({0.3, -0.5, 1.2});
  const Vec3 omega(0.2, -0.7, 0.4);
  const Quaternion dq = quaternion_rate(q, omega);
  const double h = 1e-5;
  const auto shifted = [&](double s) {
    return Quaternion{q.e0 + s * dq.e0, q.e1 + s * dq.e1, q.e2 + s * dq.e2, q.e3 + s * dq.e3};
  };
  const Mat3 dC = (make_C_BL(shifted(h)) - make_C_BL(shifted(-h))) / (2.0 * h);
  EXPECT_LT(max_abs_diff(dC, -skew(omega) * make_C_BL(q)), 1e-9);
  // The rate is orthogonal to q, so integration keeps |q| = 1 to first order.
  EXPECT_NEAR(q.e0 * dq.e0 + q.e1 * dq.e1 + q.e2 * dq.e2 + q.e3 * dq.e3, 0.0, kTol);
}

TEST(Quaternion, IntegratedConstantRateTurnsByRateTimesTime) {
  // RK4 on Eq. III-3 with a constant yaw rate: after T the attitude is a turn of w T about z.
  // RK4 with 1000 steps of 0.002 s on a rotation of 0.6 rad: global error ~ (w dt)^4 ~ 1e-14.
  const Vec3 omega(0.0, 0.0, 0.3);
  Quaternion q;
  const double dt = 0.002;
  const auto add = [](const Quaternion& a, const Quaternion& d, double s) {
    return Quaternion{a.e0 + s * d.e0, a.e1 + s * d.e1, a.e2 + s * d.e2, a.e3 + s * d.e3};
  };
  for (int i = 0; i < 1000; ++i) {
    const Quaternion k1 = quaternion_rate(q, omega);
    const Quaternion k2 = quaternion_rate(add(q, k1, 0.5 * dt), omega);
    const Quaternion k3 = quaternion_rate(add(q, k2, 0.5 * dt), omega);
    const Quaternion k4 = quaternion_rate(add(q, k3, dt), omega);
    q = add(add(add(add(q, k1, dt / 6.0), k2, dt / 3.0), k3, dt / 3.0), k4, dt / 6.0);
  }
  EXPECT_LT(max_abs_diff(make_C_BL(q), elementary_rotation(Axis::z, 0.6)), 1e-12);
}

TEST(Quaternion, IntegrationKeepsTheNormOfATumblingBody) {
  // Rate steering integrates Eq. III-3 without renormalising the state: the rate is orthogonal to
  // q, so |q| drifts only by the integrator's error. A tumble with rates varying in all three axes
  // (|w| up to 0.5 rad/s), RK4 at dt = 0.01 s for 200 s: the drift stays below 1e-10.
  Quaternion q = quaternion_from_inertial_euler({0.3, -0.2, 1.1});
  const auto add = [](const Quaternion& a, const Quaternion& d, double s) {
    return Quaternion{a.e0 + s * d.e0, a.e1 + s * d.e1, a.e2 + s * d.e2, a.e3 + s * d.e3};
  };
  const auto omega = [](double t) { return Vec3(0.3 * std::sin(0.7 * t), 0.2 + 0.1 * std::cos(0.3 * t), -0.25 * std::sin(0.2 * t + 1.0)); };
  const double dt = 0.01;
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double t = i * dt;
    const Quaternion k1 = quaternion_rate(q, omega(t));
    const Quaternion k2 = quaternion_rate(add(q, k1, 0.5 * dt), omega(t + 0.5 * dt));
    const Quaternion k3 = quaternion_rate(add(q, k2, 0.5 * dt), omega(t + 0.5 * dt));
    const Quaternion k4 = quaternion_rate(add(q, k3, dt), omega(t + dt));
    q = add(add(add(add(q, k1, dt / 6.0), k2, dt / 3.0), k3, dt / 3.0), k4, dt / 6.0);
    worst = std::max(worst, std::abs(norm(q) - 1.0));
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(Quaternion, AerodynamicInitialisationReproducesTheMatrixChain) {
  const Mat3 C_LI = make_C_LI(28.5 * kDeg, -80.6 * kDeg, 90.0 * kDeg);
  const Mat3 C_GI = make_C_GI(28.4 * kDeg, -80.5 * kDeg);
  const AerodynamicAngles aero{5.0 * kDeg, -2.0 * kDeg, 8.0 * kDeg};
  const Quaternion q = quaternion_from_aerodynamic(aero, 95.0 * kDeg, 40.0 * kDeg, C_GI, C_LI);
  const Mat3 expected = make_C_BA(aero) * make_C_AG(95.0 * kDeg, 40.0 * kDeg) * C_GI * C_LI.transpose();
  EXPECT_LT(max_abs_diff(make_C_BL(q), expected), 8 * kTol);
}

TEST(Quaternion, VerticalLaunchHandCase) {
  // Launch frame at the vehicle (geocentric latitude, no azimuth), flying straight up with zero
  // aerodynamic angles: the nose is along x_L, so [LB] maps x_L to x_B. At 90 deg flight-path
  // angle the azimuth only rolls the body about x.
  const double lat = 30.0 * kDeg, lon = 10.0 * kDeg;
  const Quaternion q = quaternion_from_aerodynamic({}, 0.0, 90.0 * kDeg, make_C_GI(lat, lon),
                                                   make_C_LI(lat, lon, 0.0));
  EXPECT_LT((make_C_BL(q) * Vec3::UnitX() - Vec3::UnitX()).norm(), 8 * kTol);
}

}  // namespace
}  // namespace openpost::math
