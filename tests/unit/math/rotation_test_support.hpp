#pragma once
// Independent references for the frame tests: elementary rotations built with Eigen's AngleAxis
// (an active rotation, transposed to the passive DCM that the manual's matrices are), and a grid
// of test angles.

#include <Eigen/Geometry>
#include <numbers>
#include <vector>

#include "openpost/core/linear_algebra.hpp"

namespace openpost::math::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline Mat3 passive_x(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix().transpose(); }
inline Mat3 passive_y(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix().transpose(); }
inline Mat3 passive_z(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix().transpose(); }

// Angles from -180 to 180 deg in uneven steps, so that no two test angles share a symmetry.
inline std::vector<double> angle_grid_rad() {
  std::vector<double> out;
  for (double d = -180.0; d <= 180.0; d += 37.0) out.push_back(d * kDeg);
  out.push_back(0.0);
  out.push_back(90.0 * kDeg);
  out.push_back(-90.0 * kDeg);
  return out;
}

inline double max_abs_diff(const Mat3& a, const Mat3& b) { return (a - b).cwiseAbs().maxCoeff(); }

}  // namespace openpost::math::test
