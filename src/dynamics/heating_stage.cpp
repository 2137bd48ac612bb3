#include "heating_stage.hpp"

#include <array>
#include <cstddef>

#include "openpost/dynamics/state_layout.hpp"

namespace openpost::dynamics {
namespace {

// The heat loads, in their state order from kHeatingIntegralIndex.
constexpr std::size_t kTotalHeat = 0, kIndicator = 1, kAttackIndicator = 2, kLaminar = 3, kTurbulent = 4;
constexpr std::array kHeatLoads{variable_id("TLHEAT"), variable_id("HIQV"), variable_id("HIALP"), variable_id("HILAM"),
                                variable_id("HITURB")};
static_assert(kHeatLoads.size() <= kHeatingIntegralCount);
constexpr std::array kPanelHeats{variable_id("HPANL1"), variable_id("HPANL2"), variable_id("HPANL3"),
                                 variable_id("HPANL4"), variable_id("HPANL5"), variable_id("HPANL6"),
                                 variable_id("HPANL7"), variable_id("HPANL8"), variable_id("HPANL9"),
                                 variable_id("HPANL10")};
static_assert(kPanelHeats.size() == vehicle::kHeatingPanelCount);

}  // namespace

void evaluate_heating(const vehicle::HeatingModel& model, std::span<const double> x, std::span<double> dxdt,
                      VariableValues& values) {
  const vehicle::HeatingAirData air{
      .density_kg_m3 = values[variable_id("DENS")],
      .airspeed_m_s = values[variable_id("VELA")],
      .mach = values[variable_id("MACH")],
      .dynamic_pressure_Pa = values[variable_id("DYNP")],
      .total_alpha_rad = values[variable_id("ALPTOT")],
      .alpha_rad = values[variable_id("ALPHA")],
      .altitude_m = values[variable_id("ALTITO")],
  };
  const vehicle::HeatRates rates = vehicle::heat_rates(model, values, air);
  values[variable_id("HEATRT")] = rates.heat_rate_W_m2;
  values[variable_id("HTURB")] = rates.turbulent_W_m2;
  values[variable_id("HRQV")] = rates.indicator_W_m2;
  values[variable_id("HKGT")] = rates.attack_factor;

  const std::span<double> load_rates = dxdt.subspan(kHeatingIntegralIndex, kHeatLoads.size());
  load_rates[kTotalHeat] = rates.heat_rate_W_m2;                // TLHEAT
  load_rates[kIndicator] = rates.indicator_W_m2;                // Eq. V-32
  load_rates[kAttackIndicator] = rates.attack_indicator_W_m2;   // Eq. V-33
  load_rates[kLaminar] = rates.laminar_indicator_W_m2;          // Eq. V-35
  load_rates[kTurbulent] = rates.turbulent_indicator_W_m2;      // Eq. V-37
  for (std::size_t i = 0; i < kHeatLoads.size(); ++i) values[kHeatLoads[i]] = x[kHeatingIntegralIndex + i];

  const auto panels = vehicle::panel_heat_loads_J_m2(model, x[kHeatingIntegralIndex + kTotalHeat]);  // Eq. V-38
  for (std::size_t i = 0; i < panels.size(); ++i) values[kPanelHeats[i]] = panels[i];
  values[variable_id("WPANL")] = model.panel_weight_N;  // Eq. V-39
}

}  // namespace openpost::dynamics
