#pragma once
// Constants of the U.S. Standard Atmospheres and the gas-law relations every model shares.
//
// Sources: U.S. Standard Atmosphere 1962 and 1976 (NOAA-S/T 76-1562), as collected in
// ../shared/reference/numerical_data.md section 3.1, and the POST manual, Eq. IV-10, which
// prints the same values. Both standards use the same R*, M0, gamma and Sutherland constants.

#include <cmath>

#include "openpost/core/constants.hpp"

namespace openpost::atmosphere {

inline constexpr double kGasConstant_J_kmol_K = 8.31432e3;       // R*, Eq. IV-10
inline constexpr double kSeaLevelMolecularWeight_kg_kmol = 28.9644;  // M0, Eq. IV-10
inline constexpr double kAirSpecificHeatRatio = 1.40;                 // gamma, Eq. IV-10
inline constexpr double kStandardEarthRadius_m = 6356766.0;           // r0 of H = r0 Z/(r0 + Z)
inline constexpr double kSeaLevelPressure_Pa = 101325.0;              // P0
inline constexpr double kSeaLevelTemperature_K = 288.15;              // T0
// g0 M0 / R*: the hydrostatic constant of Eq. IV-8, 0.034163195 K per geopotential metre.
inline constexpr double kHydrostaticConstant_K_m =
    kStandardGravity_m_s2 * kSeaLevelMolecularWeight_kg_kmol / kGasConstant_J_kmol_K;

// Sutherland's law mu = beta T^1.5 / (T + S) (Eq. IV-9, IV-10; 1976 standard Eq. 51).
struct SutherlandConstants {
  double beta_kg_m_s_sqrtK = 1.458e-6;
  double s_K = 110.4;
};

[[nodiscard]] inline double sutherland_viscosity_Pa_s(double temperature_K, const SutherlandConstants& c = {}) {
  return c.beta_kg_m_s_sqrtK * temperature_K * std::sqrt(temperature_K) / (temperature_K + c.s_K);
}

// Eq. IV-9: rho = P M / (R* T).
[[nodiscard]] inline double gas_density_kg_m3(double pressure_Pa, double temperature_K,
                                              double molecular_weight_kg_kmol = kSeaLevelMolecularWeight_kg_kmol) {
  return pressure_Pa * molecular_weight_kg_kmol / (kGasConstant_J_kmol_K * temperature_K);
}

// Eq. IV-9: C_s = (gamma R* T / M)^(1/2).
[[nodiscard]] inline double speed_of_sound_m_s(double temperature_K,
                                               double molecular_weight_kg_kmol = kSeaLevelMolecularWeight_kg_kmol,
                                               double gamma = kAirSpecificHeatRatio) {
  return std::sqrt(gamma * kGasConstant_J_kmol_K * temperature_K / molecular_weight_kg_kmol);
}

// Eq. IV-6: geopotential altitude H = R h / (R + h) from geometric altitude h.
[[nodiscard]] inline double geopotential_altitude_m(double geometric_altitude_m, double radius_m = kStandardEarthRadius_m) {
  return radius_m * geometric_altitude_m / (radius_m + geometric_altitude_m);
}

}  // namespace openpost::atmosphere
