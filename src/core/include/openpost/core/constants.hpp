#pragma once
// Defined physical constants (exact by definition; no measured values here: the planet and
// atmosphere constants belong to their models).

#include <numbers>

namespace openpost {

inline constexpr double kStandardGravity_m_s2 = 9.80665;  // g0, CGPM 1901; POST's weight = mass * g0
inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace openpost
