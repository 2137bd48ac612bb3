#include "trim_stage.hpp"

#include <array>

#include "openpost/vehicle/trim.hpp"

namespace openpost::dynamics {
namespace {

constexpr std::array kOutputs{variable_id("XCG"),   variable_id("YCG"),   variable_id("ZCG"),   variable_id("CM"),
                              variable_id("CLN"),   variable_id("AMYB"),  variable_id("AMZB"),  variable_id("TTMYB"),
                              variable_id("TTMZB"), variable_id("TMYB"),  variable_id("TMZB"),  variable_id("TRIMIP"),
                              variable_id("TRIMIY"), vehicle::kPitchFlap, vehicle::kYawFlap};

}  // namespace

vehicle::GimbalTrim evaluate_trim(const FlightModel& model, VariableValues& values, std::optional<double> throttle) {
  for (VariableId v : kOutputs) values[v] = 0.0;
  if (!model.trim.active()) return {};
  const vehicle::TrimConditions conditions{
      .dynamic_pressure_Pa = values[variable_id("DYNP")],
      .alpha_rad = values[variable_id("ALPHA")],
      .pressure_Pa = values[variable_id("PRES")],
      .temperature_K = values[variable_id("TEMP")],
      .throttle = throttle,
  };
  const vehicle::TrimResult r =
      vehicle::solve_trim(model.trim, model.aerodynamics, model.propulsion, conditions, values);
  values[variable_id("XCG")] = r.cg_R_m.x();
  values[variable_id("YCG")] = r.cg_R_m.y();
  values[variable_id("ZCG")] = r.cg_R_m.z();
  values[variable_id("CM")] = r.cm;
  values[variable_id("CLN")] = r.cn;
  values[variable_id("AMYB")] = r.pitch.aero_N_m;
  values[variable_id("AMZB")] = r.yaw.aero_N_m;
  values[variable_id("TTMYB")] = r.pitch.nontrimming_N_m;
  values[variable_id("TTMZB")] = r.yaw.nontrimming_N_m;
  values[variable_id("TMYB")] = r.pitch.trimming_N_m;
  values[variable_id("TMZB")] = r.yaw.trimming_N_m;
  const bool engines = model.trim.mode == vehicle::TrimMode::engines;
  values[variable_id("TRIMIP")] = engines ? r.pitch_rad : 0.0;
  values[variable_id("TRIMIY")] = engines ? r.yaw_rad : 0.0;
  // Under flap trim solve_trim has left DELFP and DELFY at the trimmed deflections.
  return r.gimbal(model.trim);
}

}  // namespace openpost::dynamics
