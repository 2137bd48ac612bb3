#pragma once
// Aerodynamic forces, manual Section V "Aerodynamic Calculations" (Eqs. V-14 to V-21), in the
// body frame B (x forward, y right, z down). docs/aerodynamics.md derives the signs.
//
// POST's two coefficient forms:
//   lift_drag:    C_D along, and C_L normal to, the projection of the atmosphere-relative velocity
//                 on the x_B z_B plane (drag opposes that projection; positive lift points to -z_B
//                 at alpha = 0); C_Y along +y_B.
//   axial_normal: C_A along -x_B, C_N along -z_B, C_Y along +y_B.
// They are related by the rotation through the angle of attack alpha alone (Eq. V-14), and the
// body force is F_B = q S (-C_A, C_Y, -C_N) (Eq. V-21). With zero sideslip the drag is exactly
// opposite the relative velocity; with sideslip it opposes only the velocity's x_B z_B part.
//
//   Diagnostics diags;
//   auto model = make_aerodynamics(settings, diags);   // nullopt, every problem in diags
//   AeroForces f = aerodynamic_forces(*model, values, q_Pa, alpha_rad);   // values: ALPHA, MACH...

#include <optional>
#include <string_view>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/linear_algebra.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/math/attitude.hpp"
#include "openpost/math/table_spec.hpp"
#include "openpost/vehicle/coefficient_sum.hpp"

namespace openpost::vehicle {

// The deck's AERO: 'NONE', 'LIFTDRAG', 'AXIALNORMAL'.
enum class AeroForm { none, lift_drag, axial_normal };

[[nodiscard]] std::string_view aero_form_name(AeroForm form);

// What the deck gives (STYLE.md P2), tables in SI (breakpoints in the units of their argument
// variables, radians for angles).
struct AerodynamicsSettings {
  AeroForm form = AeroForm::none;
  double reference_area_m2 = 0.0;    // SREF
  double reference_length_m = 0.0;   // LREF: for moments and Reynolds number, not the forces
  std::vector<math::TableSpec> drag_or_axial;   // CDT (lift_drag) or CAT (axial_normal)
  std::vector<math::TableSpec> lift_or_normal;  // CLT or CNT
  std::vector<math::TableSpec> side;            // CYT
  // Scale factors multiplying each whole sum (Eqs. V-15, V-16), for dispersions: CDSCL or CASCL,
  // CLSCL or CNSCL, CYSCL.
  double drag_or_axial_scale = 1.0;
  double lift_or_normal_scale = 1.0;
  double side_scale = 1.0;
};

struct AerodynamicsModel {
  AeroForm form = AeroForm::none;
  double reference_area_m2 = 0.0;
  double reference_length_m = 0.0;
  CoefficientSum drag_or_axial;   // C_D or C_A
  CoefficientSum lift_or_normal;  // C_L or C_N
  CoefficientSum side;            // C_Y
  double drag_or_axial_scale = 1.0;  // the settings' scale factors
  double lift_or_normal_scale = 1.0;
  double side_scale = 1.0;
};

// Validates and builds. Problems: AERO_SETTING_INVALID for SREF or a scale factor not > 0 (unless
// AERO = 'NONE') or LREF negative or not finite, and those of make_coefficient_sum for each
// coefficient. Under AERO = 'NONE' the tables are ignored and every coefficient is 0.
[[nodiscard]] std::optional<AerodynamicsModel> make_aerodynamics(const AerodynamicsSettings& settings,
                                                                 Diagnostics& out);

// Both forms of one set of coefficients.
struct AeroCoefficients {
  double cd = 0.0;
  double cl = 0.0;
  double cy = 0.0;
  double ca = 0.0;
  double cn = 0.0;
};

// Eq. V-14: C_A = C_D cos(alpha) - C_L sin(alpha), C_N = C_D sin(alpha) + C_L cos(alpha).
[[nodiscard]] AeroCoefficients from_lift_drag(double cd, double cl, double cy, double alpha_rad);
// The inverse of Eq. V-14: C_D = C_A cos(alpha) + C_N sin(alpha), C_L = C_N cos(alpha) - C_A sin(alpha).
[[nodiscard]] AeroCoefficients from_axial_normal(double ca, double cn, double cy, double alpha_rad);

struct AeroForces {
  AeroCoefficients coefficients;
  double drag_N = 0.0;  // q S C_D (POST's DRAG)
  double lift_N = 0.0;  // q S C_L (LIFT)
  double side_N = 0.0;  // q S C_Y
  Vec3 force_B_N = Vec3::Zero();  // Eq. V-21 (FAXB, FAYB, FAZB)
};

// The coefficients of `model` at `values` (Eqs. V-15, V-16, each times its scale factor), converted to the other form
// (Eq. V-14), and the forces (Eq. V-21) at the dynamic pressure q = rho V_A^2 / 2 (Eq. V-17) and
// the angle of attack alpha = atan2(V_A,zB, V_A,xB) (Eqs. V-18, V-19; math::attack_and_sideslip).
// The caller has put every argument and multiplier variable of the tables, ALPHA and DYNP among
// them, into `values`. The acceleration of Eq. V-22 is force_B_N divided by the mass.
[[nodiscard]] AeroForces aerodynamic_forces(const AerodynamicsModel& model, const VariableValues& values,
                                            double dynamic_pressure_Pa, double alpha_rad);
// The same from the cosine and sine of alpha (the equations of motion have them as ratios of the
// relative wind's body components, without ALPHA itself).
[[nodiscard]] AeroForces aerodynamic_forces(const AerodynamicsModel& model, const VariableValues& values,
                                            double dynamic_pressure_Pa, math::CosSin alpha);

// Eq. V-20: the total angle of attack, between x_B and the relative velocity V_A,B (body axes, any
// length), alpha_T = acos(V_A,xB / V_A) = acos(cos(alpha) cos(beta)), computed in the atan2 form
// that keeps full precision near 0 and 180 deg.
[[nodiscard]] double total_angle_of_attack_rad(const Vec3& relative_velocity_B);

}  // namespace openpost::vehicle
