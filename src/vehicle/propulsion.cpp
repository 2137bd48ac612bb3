#include "openpost/vehicle/propulsion.hpp"

#include <cmath>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "openpost/vehicle/messages.hpp"

namespace openpost::vehicle {
namespace {

std::string_view kind_name(EngineKind kind) { return kind == EngineKind::rocket ? "rocket" : "jet"; }

// The one-table sum of an engine's table input (TVACT(3), ...), or the empty sum.
std::optional<CoefficientSum> engine_table(std::string_view input, std::size_t engine,
                                           const std::optional<math::TableSpec>& spec, Diagnostics& out) {
  if (!spec) return CoefficientSum{};
  const std::string name = fmt::format("{}({})", input, engine);
  return make_coefficient_sum(name, std::span<const math::TableSpec>(&*spec, 1), out);
}

bool check_constant(const EngineSettings& e, std::string_view input, const std::optional<double>& value,
                    bool positive, Diagnostics& out) {
  if (!value) return true;
  if (std::isfinite(*value) && (positive ? *value > 0.0 : *value >= 0.0)) return true;
  out.add(make_diagnostic(messages::engine_setting_invalid, e.number, input, *value,
                          positive ? "finite and > 0" : "finite and >= 0"));
  return false;
}

std::optional<Engine> make_engine(const EngineSettings& e, const PropulsionSettings& all, Diagnostics& out) {
  const std::size_t errors_before = out.error_count();
  const bool rocket = e.kind == EngineKind::rocket;
  const auto missing = [&](std::string_view what) {
    out.add(make_diagnostic(messages::engine_data_missing, e.number, kind_name(e.kind), what));
  };
  const auto conflict = [&](std::string_view constant, std::string_view table) {
    out.add(make_diagnostic(messages::engine_data_conflict, e.number, constant, table));
  };
  check_constant(e, "TVAC", e.vacuum_thrust_N, false, out);
  check_constant(e, "ISPV", e.vacuum_isp_s, true, out);
  check_constant(e, "AE", e.exit_area_m2, false, out);
  if (rocket) {
    if (!e.vacuum_thrust_N && !e.vacuum_thrust_table) missing("vacuum thrust (TVAC or TVACT)");
    if (e.vacuum_thrust_N && e.vacuum_thrust_table) conflict("TVAC", "TVACT");
    if (!e.vacuum_isp_s && !e.flow_rate_table) missing("vacuum specific impulse or flow-rate table (ISPV or WDOTT)");
    if (e.vacuum_isp_s && e.flow_rate_table) conflict("ISPV", "WDOTT");
  } else {
    if (!e.corrected_thrust_table) missing("corrected-thrust table (TJT)");
    if (!e.corrected_flow_table) missing("corrected weight-flow table (WDJT)");
  }
  std::optional<CoefficientSum> thrust =
      rocket ? engine_table("TVACT", e.number, e.vacuum_thrust_table, out)
             : engine_table("TJT", e.number, e.corrected_thrust_table, out);
  std::optional<CoefficientSum> flow = rocket ? engine_table("WDOTT", e.number, e.flow_rate_table, out)
                                              : engine_table("WDJT", e.number, e.corrected_flow_table, out);
  if (out.error_count() > errors_before || !thrust || !flow) return std::nullopt;
  return Engine{
      .number = e.number,
      .kind = e.kind,
      .vacuum_thrust_N = e.vacuum_thrust_N.value_or(0.0),
      .vacuum_thrust_table = std::move(*thrust),
      .vacuum_isp_s = e.vacuum_isp_s.value_or(0.0),
      .flow_rate_table = std::move(*flow),
      .exit_area_m2 = rocket ? e.exit_area_m2 : 0.0,
      .incidence_pitch_rad = e.incidence_pitch_rad,
      .incidence_yaw_rad = e.incidence_yaw_rad,
      .direction_B = thrust_direction_B(e.incidence_pitch_rad, e.incidence_yaw_rad),
      .gimbal_point_R_m = e.gimbal_point_R_m,
      .trims = e.trims,
      .thrust_scale = all.thrust_scale,
      .isp_scale = all.isp_scale,
  };
}

// Inlined into the sum over the engines, where its result then stays in registers: returned
// through memory, it was read back by 16-byte loads of 8-byte stores, which the processor cannot
// forward (a stall at every engine of every derivative).
[[gnu::always_inline]] inline EngineOutput engine_output(const Engine& engine, const VariableValues& values, double eta,
                                                       double pressure_Pa, double temperature_K) {
  // The scale factors: k_T on the thrust and the flow, 1/k_I on the flow (propulsion.hpp).
  const double k_eta = eta * engine.thrust_scale;
  EngineOutput out;
  if (engine.kind == EngineKind::rocket) {
    out.vacuum_thrust_N =
        k_eta * (engine.vacuum_thrust_table.empty() ? engine.vacuum_thrust_N : engine.vacuum_thrust_table.evaluate(values));
    out.back_pressure_N = engine.exit_area_m2 * pressure_Pa;
    out.thrust_N = out.vacuum_thrust_N - out.back_pressure_N;  // Eq. V-6
    out.weight_flow_N_s = engine.flow_rate_table.empty()
                              ? out.vacuum_thrust_N / (engine.isp_scale * engine.vacuum_isp_s)  // Eq. V-8 (Isp in s)
                              : k_eta * engine.flow_rate_table.evaluate(values) / engine.isp_scale;
  } else {
    const double delta = pressure_Pa / kJetReferencePressure_Pa;
    const double theta = temperature_K / kJetReferenceTemperature_K;
    out.thrust_N = delta * k_eta * engine.vacuum_thrust_table.evaluate(values);  // Eqs. V-10, V-11
    out.weight_flow_N_s =
        delta * std::sqrt(theta) * k_eta * engine.flow_rate_table.evaluate(values) / engine.isp_scale;  // Eq. V-12
  }
  return out;
}

}  // namespace

Vec3 thrust_direction_B(double incidence_pitch_rad, double incidence_yaw_rad) {
  const double cos_yaw = std::cos(incidence_yaw_rad);
  return {cos_yaw * std::cos(incidence_pitch_rad), std::sin(incidence_yaw_rad), cos_yaw * std::sin(incidence_pitch_rad)};
}

std::optional<PropulsionModel> make_propulsion(const PropulsionSettings& settings, Diagnostics& out) {
  const std::size_t errors_before = out.error_count();
  PropulsionModel model;
  model.throttle = settings.throttle;
  if (settings.throttle_table) {
    std::optional<CoefficientSum> table =
        make_coefficient_sum("ETAT", std::span<const math::TableSpec>(&*settings.throttle_table, 1), out);
    if (table) model.throttle_table = std::move(*table);
  }
  for (const auto& [input, scale] : {std::pair{"THRSCL", settings.thrust_scale}, std::pair{"ISPSCL", settings.isp_scale}})
    if (!(std::isfinite(scale) && scale > 0.0))
      out.add(make_diagnostic(messages::propulsion_scale_invalid, input, scale));
  for (const EngineSettings& e : settings.engines) {
    if (!e.on) continue;
    if (std::optional<Engine> engine = make_engine(e, settings, out)) model.engines.push_back(std::move(*engine));
  }
  if (out.error_count() > errors_before) return std::nullopt;
  return model;
}

double throttle_setting(const PropulsionModel& model, const VariableValues& values) {
  return model.throttle_table.empty() ? model.throttle : model.throttle_table.evaluate(values);
}

EngineOutput evaluate_engine(const Engine& engine, const VariableValues& values, double eta, double pressure_Pa,
                             double temperature_K) {
  return engine_output(engine, values, eta, pressure_Pa, temperature_K);
}


EngineAngles engine_angles(const Engine& engine, const GimbalTrim& trim) {
  if (!engine.trims) return {engine.incidence_pitch_rad, engine.incidence_yaw_rad};
  return {trim.pitch_rad.value_or(engine.incidence_pitch_rad), trim.yaw_rad.value_or(engine.incidence_yaw_rad)};
}

Vec3 engine_direction_B(const Engine& engine, const GimbalTrim& trim) {
  if (!engine.trims || (!trim.pitch_rad && !trim.yaw_rad)) return engine.direction_B;
  const EngineAngles angles = engine_angles(engine, trim);
  return thrust_direction_B(angles.pitch_rad, angles.yaw_rad);
}

PropulsionOutput evaluate_propulsion(const PropulsionModel& model, const VariableValues& values, double pressure_Pa,
                                     double temperature_K, const GimbalTrim& trim) {
  return evaluate_propulsion_at(model, throttle_setting(model, values), values, pressure_Pa, temperature_K, trim);
}

PropulsionOutput evaluate_propulsion_at(const PropulsionModel& model, double eta, const VariableValues& values,
                                        double pressure_Pa, double temperature_K, const GimbalTrim& trim) {
  PropulsionOutput out;
  out.throttle = eta;
  for (const Engine& engine : model.engines) {
    const EngineOutput e = engine_output(engine, values, out.throttle, pressure_Pa, temperature_K);
    out.thrust_N += e.thrust_N;
    out.vacuum_thrust_N += e.vacuum_thrust_N;
    out.pressure_thrust_loss_N += e.back_pressure_N;
    out.weight_flow_N_s += e.weight_flow_N_s;
    out.force_B_N += e.thrust_N * engine_direction_B(engine, trim);  // Eq. V-13
  }
  return out;
}

}  // namespace openpost::vehicle
