#pragma once
// Aerodynamic heating, manual Section V "Aeroheating Calculations" (Eqs. V-23 to V-39): the heat
// rate of the option a phase selects, the turbulent heat rate, the heating indicators for trajectory
// shaping, and the ten-panel model. Pure: the caller (the equations of motion) passes the air data
// and the values of every table argument; it integrates the rates into the heat loads.
//
//   HeatingSettings settings;                         // what the deck gives (HEATOP, RNOSE, ...)
//   settings.option = HeatRateOption::chapman;
//   settings.nose_radius_m = 0.3048;
//   Diagnostics diags;
//   std::optional<HeatingModel> model = make_heating(settings, diags);  // nullopt on error
//   HeatRates r = heat_rates(*model, values, air);    // r.heat_rate_W_m2 is HEATRT

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/math/table_spec.hpp"
#include "openpost/vehicle/coefficient_sum.hpp"
#include "openpost/vehicle/heating_correlations.hpp"

namespace openpost::vehicle {

// The deck's HEATOP: the heat-rate equation HEATRT follows.
enum class HeatRateOption {
  none,              // no heating: every rate 0, the heat loads stand still
  chapman,           // Eq. V-23
  table,             // Eq. V-24: Qdot = Q_t(x1, x2, x3), the HEATT tables
  modified_chapman,  // Eq. V-25: Q_t(x1, x2, x3) times Chapman's, Q_t the HFACT tables
  turbulent,         // Eq. V-26: Q_t(x1, x2, x3) times the turbulent bracket
  centerline,        // Eqs. V-27 to V-30: maximum centreline heating
};

[[nodiscard]] std::string_view heat_rate_option_name(HeatRateOption option);

inline constexpr std::size_t kHeatingPanelCount = 10;  // "ten-panel vehicle heating model"

// What the deck gives (STYLE.md P2), in SI; tables with breakpoints in their arguments' SI units.
struct HeatingSettings {
  HeatRateOption option = HeatRateOption::none;
  double nose_radius_m = std::numeric_limits<double>::quiet_NaN();  // RNOSE (chapman, modified_chapman)
  HeatingReference reference;                                       // RHOHT, VCHT
  std::vector<math::TableSpec> heat_rate_tables;  // HEATT: values in W/m^2 (table)
  std::vector<math::TableSpec> factor_tables;     // HFACT: dimensionless (modified_chapman, turbulent)
  std::array<double, kHeatingPanelCount> panel_heat_ratios{};        // HRATIO, H_i of Eq. V-38
  std::array<double, kHeatingPanelCount> panel_unit_weights_N_m2{};  // PANWA, w_u_i of Eq. V-39
  std::array<double, kHeatingPanelCount> panel_areas_m2{};           // PANA, A_i of Eq. V-39
};

struct HeatingModel {
  HeatRateOption option = HeatRateOption::none;
  double nose_radius_m = std::numeric_limits<double>::quiet_NaN();
  HeatingReference reference;
  CoefficientSum heat_rate_table;  // HEATT, summed (0 when empty)
  CoefficientSum factor_table;     // HFACT, summed; no tables: the factor 1
  std::array<double, kHeatingPanelCount> panel_heat_ratios{};
  double panel_weight_N = 0.0;  // Eq. V-39: sum of w_u_i A_i

  [[nodiscard]] bool active() const { return option != HeatRateOption::none; }
  // Every variable its tables read (arguments and multipliers).
  [[nodiscard]] std::vector<VariableId> table_reads() const;
};

// Validates and builds. Problems: HEAT_SETTING_INVALID for a nose radius, reference density or
// speed that is not > 0 where the option uses it, a panel ratio, unit weight or area that is
// negative or not finite; HEAT_TABLE_MISSING for HEATOP = 'TABLE' without HEATT; those of
// make_coefficient_sum for HEATT and HFACT. HEATOP = 'CENTERLINE' adds the warning
// HEAT_CONSTANTS_UNCONFIRMED. Under 'NONE' the tables are ignored.
[[nodiscard]] std::optional<HeatingModel> make_heating(const HeatingSettings& settings, Diagnostics& out);

// The air data the heating reads, computed before it by the equations of motion.
struct HeatingAirData {
  double density_kg_m3 = 0.0;
  double airspeed_m_s = 0.0;  // V_A
  double mach = 0.0;
  double dynamic_pressure_Pa = 0.0;
  double total_alpha_rad = 0.0;  // Eq. V-20
  double alpha_rad = 0.0;
  double altitude_m = 0.0;
};

// The rates at one instant; the heat loads are their time integrals.
struct HeatRates {
  double heat_rate_W_m2 = 0.0;        // HEATRT, the selected option (integrand of TLHEAT)
  double turbulent_W_m2 = 0.0;        // HTURB, Eq. V-26 (times HFACT only under 'TURBULENT')
  double indicator_W_m2 = 0.0;        // HRQV, Eq. V-31: q V_A (integrand of V-32)
  double attack_factor = 1.0;         // HKGT, f(alpha_T, M) of Eqs. V-34, V-36
  double attack_indicator_W_m2 = 0.0;     // integrand of Eq. V-33: f q V_A
  double laminar_indicator_W_m2 = 0.0;    // integrand of Eq. V-35
  double turbulent_indicator_W_m2 = 0.0;  // integrand of Eq. V-37
};

// All zero when the model is not active. `values` holds every table argument (SI).
[[nodiscard]] HeatRates heat_rates(const HeatingModel& model, const VariableValues& values, const HeatingAirData& air);

// Eq. V-38: the total heat of panel i, H_i Q.
[[nodiscard]] std::array<double, kHeatingPanelCount> panel_heat_loads_J_m2(const HeatingModel& model,
                                                                          double total_heat_J_m2);

}  // namespace openpost::vehicle
