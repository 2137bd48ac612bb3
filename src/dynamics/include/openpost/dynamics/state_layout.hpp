#pragma once
// The flat state the integrators advance (STYLE.md P3): inertial position and velocity, mass,
// then the user integrals (INTGV), in that order.
//   x[0..2]  r_I (m)      x[3..5]  v_I (m/s)      x[6]  mass (kg)      x[7..]  INTG1, INTG2, ...

#include <cstddef>
#include <span>

#include "openpost/core/linear_algebra.hpp"

namespace openpost::dynamics {

inline constexpr std::size_t kPositionIndex = 0;
inline constexpr std::size_t kVelocityIndex = 3;
inline constexpr std::size_t kMassIndex = 6;
inline constexpr std::size_t kFirstIntegralIndex = 7;

[[nodiscard]] constexpr std::size_t state_size(std::size_t integral_count) { return kFirstIntegralIndex + integral_count; }

[[nodiscard]] inline Vec3 position_I(std::span<const double> x) {
  return {x[kPositionIndex], x[kPositionIndex + 1], x[kPositionIndex + 2]};
}
[[nodiscard]] inline Vec3 velocity_I(std::span<const double> x) {
  return {x[kVelocityIndex], x[kVelocityIndex + 1], x[kVelocityIndex + 2]};
}
inline void set_vector(std::span<double> x, std::size_t first, const Vec3& v) {
  x[first] = v.x();
  x[first + 1] = v.y();
  x[first + 2] = v.z();
}

}  // namespace openpost::dynamics
