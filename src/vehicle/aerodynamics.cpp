#include "openpost/vehicle/aerodynamics.hpp"

#include <cmath>
#include <utility>

#include "openpost/vehicle/messages.hpp"

namespace openpost::vehicle {

namespace {

// The deck inputs of the three sums of a form and of their scale factors, for messages.
struct CoefficientNames {
  std::string_view drag_or_axial, lift_or_normal, side;
  std::string_view drag_or_axial_scale, lift_or_normal_scale, side_scale;
};

CoefficientNames coefficient_names(AeroForm form) {
  if (form == AeroForm::axial_normal) return {"CAT", "CNT", "CYT", "CASCL", "CNSCL", "CYSCL"};
  return {"CDT", "CLT", "CYT", "CDSCL", "CLSCL", "CYSCL"};
}

void report_invalid(AeroForm form, std::string_view setting, double value, std::string_view requirement,
                    Diagnostics& out) {
  Diagnostic d = make_diagnostic(messages::aero_setting_invalid, aero_form_name(form), setting, value, requirement);
  d.key_path = std::string(setting);
  d.expected = std::string(requirement);
  out.add(std::move(d));
}

}  // namespace

std::string_view aero_form_name(AeroForm form) {
  switch (form) {
    case AeroForm::lift_drag: return "LIFTDRAG";
    case AeroForm::axial_normal: return "AXIALNORMAL";
    case AeroForm::none: break;
  }
  return "NONE";
}

std::optional<AerodynamicsModel> make_aerodynamics(const AerodynamicsSettings& settings, Diagnostics& out) {
  AerodynamicsModel model;
  model.form = settings.form;
  model.reference_area_m2 = settings.reference_area_m2;
  model.reference_length_m = settings.reference_length_m;
  bool clean = true;
  if (!(std::isfinite(settings.reference_length_m) && settings.reference_length_m >= 0.0)) {
    report_invalid(settings.form, "LREF", settings.reference_length_m, "a finite number >= 0", out);
    clean = false;
  }
  if (settings.form == AeroForm::none) {
    if (!clean) return std::nullopt;
    return model;
  }

  if (!(std::isfinite(settings.reference_area_m2) && settings.reference_area_m2 > 0.0)) {
    report_invalid(settings.form, "SREF", settings.reference_area_m2, "a finite number > 0", out);
    clean = false;
  }
  const CoefficientNames names = coefficient_names(settings.form);
  for (const auto& [name, scale] : {std::pair{names.drag_or_axial_scale, settings.drag_or_axial_scale},
                                    std::pair{names.lift_or_normal_scale, settings.lift_or_normal_scale},
                                    std::pair{names.side_scale, settings.side_scale}})
    if (!(std::isfinite(scale) && scale > 0.0)) {
      report_invalid(settings.form, name, scale, "a finite number > 0", out);
      clean = false;
    }
  std::optional<CoefficientSum> drag_or_axial = make_coefficient_sum(names.drag_or_axial, settings.drag_or_axial, out);
  std::optional<CoefficientSum> lift_or_normal =
      make_coefficient_sum(names.lift_or_normal, settings.lift_or_normal, out);
  std::optional<CoefficientSum> side = make_coefficient_sum(names.side, settings.side, out);
  if (!clean || !drag_or_axial || !lift_or_normal || !side) return std::nullopt;
  model.drag_or_axial = std::move(*drag_or_axial);
  model.lift_or_normal = std::move(*lift_or_normal);
  model.side = std::move(*side);
  model.drag_or_axial_scale = settings.drag_or_axial_scale;
  model.lift_or_normal_scale = settings.lift_or_normal_scale;
  model.side_scale = settings.side_scale;
  return model;
}

namespace {

AeroCoefficients lift_drag_to_both(double cd, double cl, double cy, math::CosSin alpha) {
  return {cd, cl, cy, cd * alpha.cos - cl * alpha.sin, cd * alpha.sin + cl * alpha.cos};  // Eq. V-14
}

AeroCoefficients axial_normal_to_both(double ca, double cn, double cy, math::CosSin alpha) {
  return {ca * alpha.cos + cn * alpha.sin, cn * alpha.cos - ca * alpha.sin, cy, ca, cn};  // Eq. V-14, inverted
}

}  // namespace

AeroCoefficients from_lift_drag(double cd, double cl, double cy, double alpha_rad) {
  return lift_drag_to_both(cd, cl, cy, math::cos_sin(alpha_rad));
}

AeroCoefficients from_axial_normal(double ca, double cn, double cy, double alpha_rad) {
  return axial_normal_to_both(ca, cn, cy, math::cos_sin(alpha_rad));
}

AeroForces aerodynamic_forces(const AerodynamicsModel& model, const VariableValues& values, double dynamic_pressure_Pa,
                              double alpha_rad) {
  return aerodynamic_forces(model, values, dynamic_pressure_Pa, math::cos_sin(alpha_rad));
}

AeroForces aerodynamic_forces(const AerodynamicsModel& model, const VariableValues& values, double dynamic_pressure_Pa,
                              math::CosSin alpha) {
  AeroForces f;
  if (model.form == AeroForm::none) return f;
  // Eqs. V-15, V-16, each sum times its scale factor (CDSCL, CLSCL, ...; 1 by default)
  const double first = model.drag_or_axial_scale * model.drag_or_axial.evaluate(values);
  const double second = model.lift_or_normal_scale * model.lift_or_normal.evaluate(values);
  const double cy = model.side_scale * model.side.evaluate(values);
  f.coefficients = model.form == AeroForm::lift_drag ? lift_drag_to_both(first, second, cy, alpha)
                                                     : axial_normal_to_both(first, second, cy, alpha);
  const double qS = dynamic_pressure_Pa * model.reference_area_m2;
  f.drag_N = qS * f.coefficients.cd;
  f.lift_N = qS * f.coefficients.cl;
  f.side_N = qS * f.coefficients.cy;
  f.force_B_N = qS * Vec3(-f.coefficients.ca, f.coefficients.cy, -f.coefficients.cn);  // Eq. V-21
  return f;
}

double total_angle_of_attack_rad(const Vec3& wind_direction_B) {
  // Eq. V-20: the angle whose cosine is the x part (as an atan2, accurate near 0 and 180 deg).
  const Vec3& u = wind_direction_B;
  return std::atan2(std::sqrt(u.y() * u.y() + u.z() * u.z()), u.x());
}

}  // namespace openpost::vehicle
