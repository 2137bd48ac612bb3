#pragma once
// Propulsion, manual Section V "Propulsion Calculations" (Eqs. V-6 to V-13): rocket and jet
// engines, each with its own data, summed into the thrust force in the body frame and the weight
// flow rate.
//
//   rocket:  T_i = eta T_vac,i - A_E,i p                                    (Eq. V-6)
//            W_dot_i = eta T_vac,i / Isp_vac,i   or a flow-rate table        (Eq. V-8)
//   jet:     T_i = delta eta (T/delta)_i,  delta = p / p_SL                  (Eqs. V-10, V-11)
//            W_dot_i = delta sqrt(theta) eta (W_dot/(delta sqrt(theta)))_i,  theta = T_atm / T_SL  (V-12)
//   F_TB = sum T_i (cos i_y cos i_p, sin i_y, cos i_y sin i_p)              (Eq. V-13)
//
// For dispersions, the scale factors k_T (THRSCL) and k_I (ISPSCL) of every engine multiply the
// vacuum thrust T_vac (a jet's T) by k_T and the flow W_dot by k_T / k_I: thrust at constant Isp,
// Isp at constant thrust. The back-pressure A_E p does not scale.
//
// with eta the throttle, T_vac the vacuum thrust (a constant or a table), Isp_vac the vacuum
// specific impulse, A_E the nozzle exit area, p and T_atm the ambient pressure and temperature,
// and i_p, i_y the engine's incidence (gimbal) angles in pitch and yaw. docs/propulsion.md
// derives the signs and says where the manual's OCR of the jet equations was read by judgment.
//
//   Diagnostics diags;
//   auto model = make_propulsion(settings, diags);          // nullopt, every problem in diags
//   PropulsionOutput out = evaluate_propulsion(*model, values, air);   // values: table arguments

#include <optional>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/linear_algebra.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/math/table_spec.hpp"
#include "openpost/vehicle/coefficient_sum.hpp"

namespace openpost::vehicle {

// "POST can simulate up to 15 engines"; OpenPOST takes more.
inline constexpr std::size_t kMaxEngines = 30;

// Sea-level reference of the jet engines' corrected thrust and flow (the 1976 standard's).
inline constexpr double kJetReferencePressure_Pa = 101325.0;
inline constexpr double kJetReferenceTemperature_K = 288.15;

enum class EngineKind { rocket, jet };

// One engine as the deck gives it (STYLE.md P2), in SI: tables by spec, angles in radians.
struct EngineSettings {
  std::size_t number = 1;  // 1-based, as the deck's ENG...(i) index: for messages
  EngineKind kind = EngineKind::rocket;
  bool on = true;
  // rocket: the vacuum thrust, a constant or a table (TVAC / TVACT), and either the vacuum
  // specific impulse or a weight-flow-rate table (ISPV / WDOTT)
  std::optional<double> vacuum_thrust_N;
  std::optional<math::TableSpec> vacuum_thrust_table;
  std::optional<double> vacuum_isp_s;
  std::optional<math::TableSpec> flow_rate_table;  // weight flow, N/s, positive
  double exit_area_m2 = 0.0;
  // jet: corrected thrust T/delta and corrected weight flow W_dot/(delta sqrt(theta)) tables
  std::optional<math::TableSpec> corrected_thrust_table;
  std::optional<math::TableSpec> corrected_flow_table;
  double incidence_pitch_rad = 0.0;  // i_p
  double incidence_yaw_rad = 0.0;    // i_y
  // static trim (docs/trim.md): the gimbal point in the body reference frame R (x aft, y right,
  // z up), and whether the trim sets this engine's gimbal angles (ENGTRM)
  Vec3 gimbal_point_R_m = Vec3::Zero();
  bool trims = false;
};

struct PropulsionSettings {
  std::vector<EngineSettings> engines;       // the engines defined, on or off
  double throttle = 1.0;                     // eta (ETA)
  std::optional<math::TableSpec> throttle_table;  // ETAT: eta from a table, instead of ETA
  double thrust_scale = 1.0;                 // k_T (THRSCL), every engine's
  double isp_scale = 1.0;                    // k_I (ISPSCL), every engine's
};

// The engine as flown: the same data with its tables built.
struct Engine {
  std::size_t number = 1;
  EngineKind kind = EngineKind::rocket;
  double vacuum_thrust_N = 0.0;       // when the table is empty
  CoefficientSum vacuum_thrust_table;  // rocket TVACT; jet: corrected thrust
  double vacuum_isp_s = 0.0;           // rocket, when the flow table is empty
  CoefficientSum flow_rate_table;      // rocket WDOTT; jet: corrected weight flow
  double exit_area_m2 = 0.0;
  double incidence_pitch_rad = 0.0;    // the deck's i_p, i_y (ENGIP, ENGIY)
  double incidence_yaw_rad = 0.0;
  Vec3 direction_B = Vec3::UnitX();    // the unit thrust direction of Eq. V-13 at those angles
  Vec3 gimbal_point_R_m = Vec3::Zero();  // static trim: where the thrust acts, frame R
  bool trims = false;                    // static trim sets its gimbal angles
  double thrust_scale = 1.0;             // k_T and k_I of the settings
  double isp_scale = 1.0;
};

// The gimbal angles static trim gives the trimming engines (Eqs. VI-21, VI-25); a plane it does
// not trim keeps each engine's own incidence.
struct GimbalTrim {
  std::optional<double> pitch_rad;
  std::optional<double> yaw_rad;
};

struct PropulsionModel {
  std::vector<Engine> engines;  // the engines that are on
  double throttle = 1.0;
  CoefficientSum throttle_table;
  [[nodiscard]] bool thrusting() const { return !engines.empty(); }
};

// Validates and builds; only the engines that are on are kept. Problems (PROPULSION_*): a rocket
// without vacuum thrust or without Isp or flow table, both a constant and a table, a jet without
// its two tables, a negative or non-finite constant, a scale factor not > 0, and those of the
// tables (make_coefficient_sum).
[[nodiscard]] std::optional<PropulsionModel> make_propulsion(const PropulsionSettings& settings, Diagnostics& out);

struct PropulsionOutput {
  double throttle = 1.0;                // eta
  double thrust_N = 0.0;                // sum of the engines' thrust magnitudes, T_R + T_J
  double vacuum_thrust_N = 0.0;         // eta k_T sum T_vac,i of the rockets (the ideal velocity's, Eq. VII-28)
  double pressure_thrust_loss_N = 0.0;  // sum A_E,i p (the back-pressure loss, Eq. VII-28)
  double weight_flow_N_s = 0.0;         // propellant consumed per second (positive); W_dot = -this
  Vec3 force_B_N = Vec3::Zero();        // Eq. V-13 times the mass (FTXB, FTYB, FTZB)
};

// The thrust and flow at the ambient `pressure_Pa` and `temperature_K`, the tables read from
// `values` (their argument variables are set by the caller), the trimming engines at `trim`.
[[nodiscard]] PropulsionOutput evaluate_propulsion(const PropulsionModel& model, const VariableValues& values,
                                                   double pressure_Pa, double temperature_K,
                                                   const GimbalTrim& trim = {});
// The same at the throttle `eta` instead of ETA or ETAT: generalized acceleration steering solves
// for it (docs/steering.md).
[[nodiscard]] PropulsionOutput evaluate_propulsion_at(const PropulsionModel& model, double eta,
                                                      const VariableValues& values, double pressure_Pa,
                                                      double temperature_K, const GimbalTrim& trim = {});

// One engine's share of evaluate_propulsion, at the throttle `eta` (throttle_setting).
struct EngineOutput {
  double thrust_N = 0.0;          // T_i
  double vacuum_thrust_N = 0.0;   // eta k_T T_vac,i (rockets)
  double back_pressure_N = 0.0;   // A_E,i p (rockets)
  double weight_flow_N_s = 0.0;
};
[[nodiscard]] double throttle_setting(const PropulsionModel& model, const VariableValues& values);
[[nodiscard]] EngineOutput evaluate_engine(const Engine& engine, const VariableValues& values, double eta,
                                           double pressure_Pa, double temperature_K);

// The incidence angles of `engine`: the trim's where it trims, else its own.
struct EngineAngles {
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};
[[nodiscard]] EngineAngles engine_angles(const Engine& engine, const GimbalTrim& trim);
// The unit thrust direction of `engine` at those angles (Eq. V-13).
[[nodiscard]] Vec3 engine_direction_B(const Engine& engine, const GimbalTrim& trim);

// Eq. V-13's direction from the incidence angles: (cos i_y cos i_p, sin i_y, cos i_y sin i_p).
// A positive pitch incidence turns the thrust towards +z_B (down: for an engine aft of the centre
// of gravity, a nose-up moment), a positive yaw incidence towards +y_B (right).
[[nodiscard]] Vec3 thrust_direction_B(double incidence_pitch_rad, double incidence_yaw_rad);

}  // namespace openpost::vehicle
