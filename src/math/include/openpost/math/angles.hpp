#pragma once
// Angle wrapping shared by every output that reports an angle in a fixed range.

#include <cmath>
#include <numbers>

namespace openpost::math {

inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// How far below 2 pi a wrapped angle is taken as 0: 64 ulps of 2 pi (5.7e-14 rad). An angle whose
// true value is 0 comes out of atan2 and fmod a few ulps below 2 pi (the conic's arguments and
// anomalies were seen up to 7 ulps, 6e-15 rad, below it), and the printout's 10 significant
// digits show that as 360 deg. The band is kept at rounding size so that it moves no state: the
// elements -> state round trip closes to 1e-12 even where the perigee is known to 1e-10 only. A
// true angle within 5e-8 deg of 360 that is not rounding still prints as 360 at 10 digits.
inline constexpr double kWrapToZeroRad = 0x1p-44;  // 64 ulp(2 pi): 2 pi is in [4, 8), ulp 2^-50

// x in [0, 2 pi - kWrapToZeroRad]: within kWrapToZeroRad below 2 pi reads 0; NaN stays NaN.
[[nodiscard]] inline double wrap_two_pi(double x) {
  double w = std::fmod(x, kTwoPi);  // exact
  if (w < 0.0) w += kTwoPi;         // -tiny + 2 pi rounds to 2 pi, -1e-15 to 2 pi - 1e-15
  return kTwoPi - w < kWrapToZeroRad ? 0.0 : w;
}

// x in (-pi, pi]: wrap_two_pi(x), less 2 pi above pi; NaN stays NaN.
[[nodiscard]] inline double wrap_pi(double x) {
  const double w = wrap_two_pi(x);
  return w > std::numbers::pi ? w - kTwoPi : w;
}

}  // namespace openpost::math
