#include "openpost/vehicle/heating_correlations.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "openpost/core/units.hpp"

namespace openpost::vehicle {
namespace {

constexpr double kBtuPerFt2s_W_m2 = kBtuIT_J / (kFoot_m * kFoot_m);  // 1 Btu/ft^2/s = 11356.53 W/m^2

// Eq. V-23's constant, 17600 Btu/(ft^1.5 s) (Detra, Kemp and Riddell 1957), to W/m^1.5: the nose
// radius in ft is R_N / 0.3048, so 1/sqrt(R_N[ft]) = sqrt(0.3048) / sqrt(R_N[m]).
const double kChapman_W_m15 = 17600.0 * kBtuPerFt2s_W_m2 * std::sqrt(kFoot_m);
constexpr double kTurbulent_W_m2 = 1500.0 * kBtuPerFt2s_W_m2;  // Eq. V-26's 1500 Btu/ft^2/s

// a[0] + a[1] x + ... + a[5] x^5 (Horner).
double polynomial(const std::array<double, 6>& a, double x) {
  double p = 0.0;
  for (auto c = a.rbegin(); c != a.rend(); ++c) p = p * x + *c;
  return p;
}

// Eqs. V-27 to V-29, the coefficients as the OCR of the manual reads them (docs/heating.md).
constexpr std::array<double, 6> kAltitudeCorrection{1.06112, -6.16586, 22.52598, -35.28030, 13.12090, -20.58235};
constexpr std::array<double, 6> kReferenceHigh{277.93332, 134.55760, -807.75941, 2.90536, 722.36896, -311.40176};
constexpr std::array<double, 6> kReferenceLow{115.39692,   -34881.13588, 69588.28181,
                                              -71534.98453, 37506.13054,  -8048.55112};
constexpr std::array<double, 6> kAttack{0.01136, 0.01343, 0.30535, -1.06269, 1.42672, -0.75623};
constexpr double kReferenceBreak_m = 103600.0;

}  // namespace

double chapman_heat_rate_W_m2(double density_kg_m3, double speed_m_s, double nose_radius_m,
                              const HeatingReference& ref) {
  return kChapman_W_m15 / std::sqrt(nose_radius_m) * std::sqrt(density_kg_m3 / ref.density_kg_m3) *
         std::pow(speed_m_s / ref.speed_m_s, 3.15);  // Eq. V-23
}

double turbulent_heat_rate_W_m2(double density_kg_m3, double speed_m_s, const HeatingReference& ref) {
  return kTurbulent_W_m2 * std::pow(density_kg_m3 / ref.density_kg_m3, 0.8) *
         std::pow(speed_m_s / ref.speed_m_s, 3.18);  // Eq. V-26
}

double centerline_altitude_correction_m(double speed_m_s) {
  return 1e5 * polynomial(kAltitudeCorrection, speed_m_s / 1e4);  // Eq. V-27
}

double centerline_reference_heat_rate_W_m2(double h_ref_m) {
  const double y = h_ref_m / 1e5;  // Eq. V-28
  return h_ref_m >= kReferenceBreak_m ? 1e-2 * polynomial(kReferenceHigh, y) : 1e-4 * polynomial(kReferenceLow, y);
}

double centerline_attack_ratio(double alpha_rad) {
  const double x = 1e2 * polynomial(kAttack, alpha_rad * 180.0 / std::numbers::pi / 1e2);  // Eq. V-29
  const double ln_x = std::log(x);
  return ln_x * ln_x;
}

double centerline_heat_rate_W_m2(double altitude_m, double speed_m_s, double alpha_rad) {
  const double h_ref_m = altitude_m + centerline_altitude_correction_m(speed_m_s);  // Eq. V-27
  return centerline_attack_ratio(alpha_rad) * centerline_reference_heat_rate_W_m2(h_ref_m);  // Eq. V-30
}

double attack_heating_factor(double total_alpha_rad, double mach) {
  const double s = std::sin(total_alpha_rad);
  const double m2s2 = mach * mach * s * s;
  const double log_p = std::log1p(1.4 * m2s2);  // ln(1 + 7/5 M^2 sin^2 alpha)
  // K - 1 = 5/M^2 [1 - p^(2/7)] = -5 s^2 expm1(2/7 ln p) / (M^2 s^2), whose limit at M s -> 0 is -2 s^2.
  const double k_minus_1 = m2s2 > 0.0 ? -5.0 * s * s * std::expm1(2.0 / 7.0 * log_p) / m2s2 : -2.0 * s * s;
  return std::exp(5.0 / 7.0 * log_p) * (1.0 + k_minus_1);  // Eq. V-34
}

}  // namespace openpost::vehicle
