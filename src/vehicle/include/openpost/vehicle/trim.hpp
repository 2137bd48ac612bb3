#pragma once
// Static trim, manual Section VI "Static Trim" (Eqs. VI-18 to VI-26): the engine gimbal angles or
// the flap deflections that balance the pitch and yaw moments of the thrust and aerodynamic
// forces about the centre of gravity, M = 0 (Eq. VI-18), found each derivative evaluation by
// successive approximation on the small-angle (linearised) solution.
//
// The points are given in the body reference frame R (x aft, y right, z up: [BR] = diag(-1, 1, -1),
// Eq. III-11); the moments are the y_B (pitch, positive nose up) and z_B (yaw, positive nose
// right) components of r x F about the c.g., with Delta = (c.g.) - (point) in R:
//   A_MP = q S (C_M l + C_N Dx_R - C_A Dz_R)                                (Eq. VI-19)
//   A_MY = q S (C_n l + C_Y Dx_R - C_A Dy_R)                                (Eq. VI-23)
//   pitch, engine i: T_i cos i_y (cos i_p Dz_p - sin i_p Dx_p)             (Eqs. VI-20, VI-21)
//   yaw,   engine i: T_i (cos i_p cos i_y Dy_p + sin i_y Dx_p)             (Eqs. VI-24, VI-25)
//   0 = A_MP + T_M1P + T_M2P,   0 = A_MY + T_M1Y + T_M2Y                    (Eqs. VI-22, VI-26)
// docs/trim.md derives the signs from r x F.
//
//   auto trim = make_trim(settings, aero, propulsion, diags);     // nullopt, every problem in diags
//   TrimResult r = solve_trim(*trim, aero, propulsion, conditions, values);   // throws on failure

#include <array>
#include <cstddef>
#include <numbers>
#include <optional>
#include <string_view>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/linear_algebra.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/core/variables.hpp"
#include "openpost/math/table_spec.hpp"
#include "openpost/vehicle/aerodynamics.hpp"
#include "openpost/vehicle/coefficient_sum.hpp"
#include "openpost/vehicle/propulsion.hpp"

namespace openpost::vehicle {

// The deck's TRIM: the planes balanced.
enum class TrimPlanes { none, pitch, yaw, both };
// The deck's TRIMOD: what is moved.
enum class TrimMode { engines, flaps };

[[nodiscard]] std::string_view trim_planes_name(TrimPlanes planes);
[[nodiscard]] std::string_view trim_mode_name(TrimMode mode);

// The flap deflections flap trim sets, pitch and yaw: table arguments of the aerodynamic tables.
inline constexpr VariableId kPitchFlap = variable_id("DELFP");
inline constexpr VariableId kYawFlap = variable_id("DELFY");

// What the deck gives (STYLE.md P2), in SI, points in the frame R. The engines' gimbal points and
// trimming flags are in their EngineSettings.
struct TrimSettings {
  TrimPlanes planes = TrimPlanes::none;
  TrimMode mode = TrimMode::engines;
  std::array<std::optional<double>, 3> cg_R_m;             // XCG YCG ZCG
  std::array<std::optional<math::TableSpec>, 3> cg_tables;  // XCGT YCGT ZCGT, instead of a constant
  Vec3 aero_reference_R_m = Vec3::Zero();                   // XREF YREF ZREF
  std::vector<math::TableSpec> pitch_moment_tables;         // CMT: C_M, summed (Eq. V-15)
  std::vector<math::TableSpec> yaw_moment_tables;           // CLNT: C_n
  double pitch_limit_rad = std::numbers::pi / 2.0;         // TRIMLP: |i_p| or |DELFP| at most
  double yaw_limit_rad = std::numbers::pi / 2.0;           // TRIMLY
  double tolerance = 1e-10;         // TRIMTL: |M| <= tolerance times the sum of its terms' magnitudes
  std::size_t max_iterations = 20;  // TRIMIT
};

struct TrimModel {
  TrimPlanes planes = TrimPlanes::none;
  TrimMode mode = TrimMode::engines;
  Vec3 cg_R_m = Vec3::Zero();              // the constants (0 where a table is given)
  std::array<CoefficientSum, 3> cg_tables;  // non-empty: the c.g. component from the table
  Vec3 aero_reference_R_m = Vec3::Zero();
  CoefficientSum pitch_moment;  // C_M
  CoefficientSum yaw_moment;    // C_n
  double pitch_limit_rad = std::numbers::pi / 2.0;
  double yaw_limit_rad = std::numbers::pi / 2.0;
  double tolerance = 1e-10;
  std::size_t max_iterations = 20;

  [[nodiscard]] bool active() const { return planes != TrimPlanes::none; }
  [[nodiscard]] bool trims_pitch() const { return planes == TrimPlanes::pitch || planes == TrimPlanes::both; }
  [[nodiscard]] bool trims_yaw() const { return planes == TrimPlanes::yaw || planes == TrimPlanes::both; }
  // The variables the c.g. and moment tables read (arguments and multipliers).
  [[nodiscard]] std::vector<VariableId> table_reads() const;
};

// Validates and builds against the phase's aerodynamics and engines. Problems: TRIM_SETTING_INVALID
// (a limit not in (0, 90] deg, a tolerance not > 0, no iterations), TRIM_GEOMETRY_MISSING (no c.g.
// component given), TRIM_NO_TRIMMING_ENGINE, TRIM_FLAPS_WITHOUT_AERODYNAMICS, TRIM_DEFLECTION_UNUSED
// (no aerodynamic table takes a trimmed plane's deflection), TRIM_TABLE_READS_TRIM (a table takes a
// trim output other than the deflections, or a c.g. or engine table a deflection), and those of
// make_coefficient_sum. Under TRIM = 'NONE' nothing is checked and the tables are ignored.
[[nodiscard]] std::optional<TrimModel> make_trim(const TrimSettings& settings, const AerodynamicsModel& aero,
                                                 const PropulsionModel& propulsion, Diagnostics& out);

// What the trim reads of the flight condition, besides the table arguments in `values`.
struct TrimConditions {
  double dynamic_pressure_Pa = 0.0;
  double alpha_rad = 0.0;
  double pressure_Pa = 0.0;     // for the engines' thrust (Eqs. V-6, V-10)
  double temperature_K = 0.0;
  std::optional<double> throttle;  // instead of ETA or ETAT (acceleration steering's solved throttle)
};

// The moments in one plane (N m): aerodynamic, non-trimming and trimming engines.
struct PlaneMoments {
  double aero_N_m = 0.0;         // A_MP or A_MY
  double nontrimming_N_m = 0.0;  // T_M1P or T_M1Y
  double trimming_N_m = 0.0;     // T_M2P or T_M2Y
  [[nodiscard]] double total_N_m() const { return aero_N_m + nontrimming_N_m + trimming_N_m; }
};

struct TrimResult {
  // The trim controls: the trimming engines' gimbal angles (TRIMOD = 'ENGINES') or the flap
  // deflections DELFP, DELFY ('FLAPS'); 0 in a plane not trimmed.
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  Vec3 cg_R_m = Vec3::Zero();
  PlaneMoments pitch;  // about y_B, positive nose up
  PlaneMoments yaw;    // about z_B, positive nose right
  double cm = 0.0;     // C_M
  double cn = 0.0;     // C_n
  std::size_t iterations = 0;
  // The angles the propulsion gives the trimming engines.
  [[nodiscard]] GimbalTrim gimbal(const TrimModel& model) const;
};

// The trim at the flight condition: Newton's iteration from zero deflection, whose first step is
// the manual's small-angle solution. Under flap trim it leaves DELFP and DELFY at their trimmed
// values in `values` (the aerodynamic forces then read them). Throws DiagnosticError
// (TRIM_LIMIT_REACHED, TRIM_NOT_CONVERGED, TRIM_NO_AUTHORITY) when a plane cannot be balanced.
[[nodiscard]] TrimResult solve_trim(const TrimModel& model, const AerodynamicsModel& aero,
                                    const PropulsionModel& propulsion, const TrimConditions& conditions,
                                    VariableValues& values);

}  // namespace openpost::vehicle
