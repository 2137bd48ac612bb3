#include "openpost/vehicle/heating.hpp"

#include <cmath>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "openpost/core/units.hpp"
#include "openpost/core/variables.hpp"
#include "openpost/vehicle/heating_messages.hpp"

namespace openpost::vehicle {
namespace {

class SettingsCheck {
 public:
  SettingsCheck(HeatRateOption option, Diagnostics& out) : option_(option), out_(out) {}

  void require(bool ok, std::string_view setting, double value, std::string_view requirement) {
    if (ok) return;
    const std::string shown = std::isnan(value) ? std::string("(not set)") : fmt::format("{}", value);
    Diagnostic d = make_diagnostic(heating_messages::setting_invalid, heat_rate_option_name(option_), setting, shown,
                                   requirement);
    d.key_path = std::string(setting);
    d.expected = std::string(requirement);
    out_.add(std::move(d));
    clean_ = false;
  }
  void positive(double value, std::string_view setting) {
    require(std::isfinite(value) && value > 0.0, setting, value, "a finite number > 0");
  }
  void panel_values(const std::array<double, kHeatingPanelCount>& values, std::string_view input) {
    for (std::size_t i = 0; i < values.size(); ++i)
      require(std::isfinite(values[i]) && values[i] >= 0.0, fmt::format("{}({})", input, i + 1), values[i],
              "a finite number >= 0");
  }
  void fail() { clean_ = false; }
  [[nodiscard]] bool clean() const { return clean_; }

 private:
  HeatRateOption option_;
  Diagnostics& out_;
  bool clean_ = true;
};

bool uses_nose_radius(HeatRateOption option) {
  return option == HeatRateOption::chapman || option == HeatRateOption::modified_chapman;
}

void append_reads(const CoefficientSum& sum, std::vector<VariableId>& reads) {
  for (const CoefficientTable& table : sum.tables()) {
    reads.insert(reads.end(), table.arguments.begin(), table.arguments.end());
    if (table.multiplier_variable) reads.push_back(*table.multiplier_variable);
  }
}

// The heating is computed after every variable but its own: a table may not take one of those.
bool reads_no_heating(const CoefficientSum& sum, std::string_view input, Diagnostics& out) {
  std::vector<VariableId> reads;
  append_reads(sum, reads);
  bool ok = true;
  for (VariableId v : reads)
    if (variable_info(v).category == "heating") {
      Diagnostic d = make_diagnostic(heating_messages::table_reads_heating, input, variable_info(v).name);
      d.key_path = std::string(input);
      out.add(std::move(d));
      ok = false;
    }
  return ok;
}

}  // namespace

std::string_view heat_rate_option_name(HeatRateOption option) {
  switch (option) {
    case HeatRateOption::chapman: return "CHAPMAN";
    case HeatRateOption::table: return "TABLE";
    case HeatRateOption::modified_chapman: return "MODCHAPMAN";
    case HeatRateOption::turbulent: return "TURBULENT";
    case HeatRateOption::centerline: return "CENTERLINE";
    case HeatRateOption::none: break;
  }
  return "NONE";
}

std::vector<VariableId> HeatingModel::table_reads() const {
  std::vector<VariableId> reads;
  append_reads(heat_rate_table, reads);
  append_reads(factor_table, reads);
  return reads;
}

std::optional<HeatingModel> make_heating(const HeatingSettings& settings, Diagnostics& out) {
  HeatingModel model;
  model.option = settings.option;
  if (!model.active()) return model;

  SettingsCheck check(settings.option, out);
  if (uses_nose_radius(settings.option)) check.positive(settings.nose_radius_m, "RNOSE");
  check.positive(settings.reference.density_kg_m3, "RHOHT");
  check.positive(settings.reference.speed_m_s, "VCHT");
  check.panel_values(settings.panel_heat_ratios, "HRATIO");
  check.panel_values(settings.panel_unit_weights_N_m2, "PANWA");
  check.panel_values(settings.panel_areas_m2, "PANA");
  if (settings.option == HeatRateOption::table && settings.heat_rate_tables.empty()) {
    out.add(make_diagnostic(heating_messages::table_missing, heat_rate_option_name(settings.option), "HEATT"));
    check.fail();
  }
  if (settings.option == HeatRateOption::centerline)
    out.add(make_diagnostic(heating_messages::constants_unconfirmed, heat_rate_option_name(settings.option)));

  const bool uses_rate_table = settings.option == HeatRateOption::table;
  const bool uses_factor = settings.option == HeatRateOption::modified_chapman ||
                           settings.option == HeatRateOption::turbulent;
  std::optional<CoefficientSum> rate_table =
      make_coefficient_sum("HEATT", uses_rate_table ? settings.heat_rate_tables : std::vector<math::TableSpec>{}, out);
  std::optional<CoefficientSum> factor =
      make_coefficient_sum("HFACT", uses_factor ? settings.factor_tables : std::vector<math::TableSpec>{}, out);
  if (!check.clean() || !rate_table || !factor) return std::nullopt;
  const bool rate_reads_ok = reads_no_heating(*rate_table, "HEATT", out);
  if (!reads_no_heating(*factor, "HFACT", out) || !rate_reads_ok) return std::nullopt;

  model.nose_radius_m = settings.nose_radius_m;
  model.reference = settings.reference;
  model.heat_rate_table = std::move(*rate_table);
  model.factor_table = std::move(*factor);
  model.panel_heat_ratios = settings.panel_heat_ratios;
  for (std::size_t i = 0; i < kHeatingPanelCount; ++i)
    model.panel_weight_N += settings.panel_unit_weights_N_m2[i] * settings.panel_areas_m2[i];  // Eq. V-39
  return model;
}

HeatRates heat_rates(const HeatingModel& model, const VariableValues& values, const HeatingAirData& air) {
  HeatRates r;
  if (!model.active()) return r;
  const double rho = air.density_kg_m3, v = air.airspeed_m_s;
  const double factor = model.factor_table.empty() ? 1.0 : model.factor_table.evaluate(values);
  const double turbulent = turbulent_heat_rate_W_m2(rho, v, model.reference);  // Eq. V-26's bracket
  r.turbulent_W_m2 = model.option == HeatRateOption::turbulent ? factor * turbulent : turbulent;
  switch (model.option) {
    case HeatRateOption::chapman:  // Eq. V-23
      r.heat_rate_W_m2 = chapman_heat_rate_W_m2(rho, v, model.nose_radius_m, model.reference);
      break;
    case HeatRateOption::table:  // Eq. V-24
      r.heat_rate_W_m2 = model.heat_rate_table.evaluate(values);
      break;
    case HeatRateOption::modified_chapman:  // Eq. V-25
      r.heat_rate_W_m2 = factor * chapman_heat_rate_W_m2(rho, v, model.nose_radius_m, model.reference);
      break;
    case HeatRateOption::turbulent:  // Eq. V-26
      r.heat_rate_W_m2 = r.turbulent_W_m2;
      break;
    case HeatRateOption::centerline:  // Eqs. V-27 to V-30
      r.heat_rate_W_m2 = centerline_heat_rate_W_m2(air.altitude_m, v, air.alpha_rad);
      break;
    case HeatRateOption::none:
      break;
  }
  // Heating indicators for trajectory shaping (Eqs. V-31 to V-37).
  r.indicator_W_m2 = air.dynamic_pressure_Pa * v;                                        // Eq. V-31
  r.attack_factor = attack_heating_factor(air.total_alpha_rad, air.mach);                 // Eqs. V-34, V-36
  r.attack_indicator_W_m2 = r.attack_factor * r.indicator_W_m2;                           // Eq. V-33
  r.laminar_indicator_W_m2 = r.attack_factor * chapman_heat_rate_W_m2(rho, v, kFoot_m, model.reference);  // V-35, R_N = 1 ft
  r.turbulent_indicator_W_m2 = r.attack_factor * turbulent;                               // Eq. V-37
  return r;
}

std::array<double, kHeatingPanelCount> panel_heat_loads_J_m2(const HeatingModel& model, double total_heat_J_m2) {
  std::array<double, kHeatingPanelCount> loads{};
  for (std::size_t i = 0; i < kHeatingPanelCount; ++i) loads[i] = model.panel_heat_ratios[i] * total_heat_J_m2;  // V-38
  return loads;
}

}  // namespace openpost::vehicle
