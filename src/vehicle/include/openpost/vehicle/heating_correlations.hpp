#pragma once
// The closed-form aeroheating correlations of the manual's "Aeroheating Calculations" (Section V,
// Eqs. V-23 to V-37), each a pure function of SI values returning SI (W/m^2). The manual writes
// the constants in English units (Btu/ft^2/s, ft, ft/s); each is converted once, here, through
// core/units.hpp (IT Btu, international foot). docs/heating.md says which constants were
// confirmed against an independent source and which are the manual's OCR alone.

namespace openpost::vehicle {

// Reference values the correlations divide by (deck RHOHT, VCHT).
struct HeatingReference {
  double density_kg_m3 = 1.225;  // rho_0, sea-level density (US 1976: 1.225 kg/m^3)
  double speed_m_s = 7924.8;     // V_c, reference circular orbital velocity, 26 000 ft/s
};

// Eq. V-23, Chapman (Detra-Kemp-Riddell form):
//   Qdot = 17600 / sqrt(R_N) (rho / rho_0)^0.5 (V / V_c)^3.15   [Btu/ft^2/s, R_N in ft].
[[nodiscard]] double chapman_heat_rate_W_m2(double density_kg_m3, double speed_m_s, double nose_radius_m,
                                            const HeatingReference& ref);

// The bracket of Eq. V-26, turbulent flow: 1500 (rho / rho_0)^0.8 (V / V_c)^3.18 [Btu/ft^2/s].
[[nodiscard]] double turbulent_heat_rate_W_m2(double density_kg_m3, double speed_m_s, const HeatingReference& ref);

// Maximum centreline heating (Eqs. V-27 to V-30), SI as the manual prints it (h in m, V in m/s).
// The coefficients are the manual's OCR only (docs/heating.md: not confirmed).
[[nodiscard]] double centerline_altitude_correction_m(double speed_m_s);     // Eq. V-27: Delta h
[[nodiscard]] double centerline_reference_heat_rate_W_m2(double h_ref_m);    // Eq. V-28: Qdot_ref
[[nodiscard]] double centerline_attack_ratio(double alpha_rad);              // Eq. V-29
[[nodiscard]] double centerline_heat_rate_W_m2(double altitude_m, double speed_m_s, double alpha_rad);  // V-30

// Eq. V-34 (and V-36, K_GT): the angle-of-attack factor of the heating indicators,
//   f(alpha, M) = (1 + 7/5 M^2 sin^2 alpha)^(5/7) K,
//   K = 1 + 5/M^2 [1 - (1 + 7/5 M^2 sin^2 alpha)^(2/7)],
// 1 at zero angle of attack; at M = 0 the limit K = 1 - 2 sin^2 alpha.
[[nodiscard]] double attack_heating_factor(double total_alpha_rad, double mach);

}  // namespace openpost::vehicle
