#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "openpost/core/constants.hpp"
#include "openpost/core/deck_variables.hpp"
#include "openpost/dynamics/equations_of_motion.hpp"
#include "openpost/math/angles.hpp"
#include "openpost/math/frames.hpp"
#include "openpost/orbit/conic.hpp"
#include "openpost/orbit/conic_variables.hpp"
#include "openpost/planet/planet_position.hpp"
#include "attitude.hpp"
#include "auxiliary_outputs.hpp"
#include "variable_groups.hpp"

namespace openpost::dynamics {

using namespace variable_groups;

// Eq. VII-7: gamma = sin^-1(u_r . u_v), positive up; Az = tan^-1(v_East / v_North) in G, clockwise
// from North, in [0, 360) deg. Both 0 for a zero velocity, the azimuth 0 for a vertical one.
void set_heading(VariableValues& values, const Vec3& v_I, const Vec3& u_r, const Mat3& C_GI, VariableId gamma,
                 VariableId azimuth) {
  const double speed = v_I.norm();
  const Vec3 v_G = C_GI * v_I;
  values[gamma] = speed > 0.0 ? std::asin(std::clamp(u_r.dot(v_I) / speed, -1.0, 1.0)) : 0.0;
  values[azimuth] = (v_G.x() != 0.0 || v_G.y() != 0.0) ? math::wrap_two_pi(std::atan2(v_G.y(), v_G.x())) : 0.0;
}

namespace {

bool in(const Triple& set, VariableId variable) { return std::ranges::find(set, variable) != set.end(); }

// The attitude outputs evaluate_derivative leaves to evaluate_auxiliary.
AttitudeOutputs auxiliary_attitude(const FlightModel& model) {
  return {.aerodynamic = !model.derivative_needs_aerodynamic_angles, .euler = !model.derivative_needs_euler_angles};
}

// The target's variables evaluate_derivative writes.
constexpr std::array kTargetDerivativeOutputs{kTargetPosition, kTargetVelocity, kTargetAcceleration,
                                              kRelativePosition, kRelativeVelocityToTarget, kRelativeAcceleration};

bool written_by_target_derivative(VariableId variable) {
  return std::ranges::any_of(kTargetDerivativeOutputs, [&](const Triple& t) { return in(t, variable); });
}

// The velocity margin (Eq. VII-29), the margin required (DVMPCT percent of VIDEAL) and the excess
// velocity (Eq. VII-30), from the weights, ISPV and VIDEAL the derivative wrote.
void set_velocity_margin(const FlightModel& model, VariableValues& values) {
  const double weight_N = values[kWeight];
  const double propellant_N = values[kPropellant];
  values[kVelocityMargin] = kStandardGravity_m_s2 * values[kVacuumIsp] * std::log(weight_N / (weight_N - propellant_N));
  values[kMarginRequired] = 0.01 * model.margin_percent * values[kVelocityLosses[0]];
  values[kExcessVelocity] = values[kVelocityMargin] - values[kMarginRequired];
}

// The frame matrices of the "frames" category (catalog/frame_variables.hpp), nine elements each in
// kFrameMatrices' order, row by row.
void set_frames(const FlightModel& model, const Mat3& C_GI, VariableValues& values) {
  constexpr std::size_t kFirst = static_cast<std::size_t>(variable_id("IG11"));
  static_assert(static_cast<std::size_t>(variable_id("RB33")) == kFirst + 9 * catalog::kFrameMatrices.size() - 1);
  Mat3 C_BR;  // Eq. III-11
  C_BR << -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0;
  const std::array<Mat3, 6> matrices{
      C_GI,                                                              // [IG], Eq. III-6
      model.C_LI,                                                        // [IL], Eq. III-2
      math::make_C_EI(model.planet.rotation_rate_rad_s, values[kTime]),  // [IP], Eq. III-10
      velocity_frame_C_AG(C_GI * components(values, kAirVelocity)),      // [GA], Eq. III-8
      body_axes_C_BI(values) * model.C_LI.transpose(),                   // [LB] = [IB][IL]^T
      C_BR,                                                              // [RB]
  };
  for (std::size_t m = 0; m < matrices.size(); ++m)
    for (Eigen::Index i = 0; i < 3; ++i)
      for (Eigen::Index j = 0; j < 3; ++j)
        values[static_cast<VariableId>(kFirst + 9 * m + static_cast<std::size_t>(3 * i + j))] = matrices[m](i, j);
}

}  // namespace

bool is_unsteered_aerodynamic_angle(const FlightModel& model, VariableId variable) {
  const std::optional<guidance::AngleSet> steered = steered_angle_set(model);
  return variable == kTotalAlpha ||
         (in(kAerodynamicAngles, variable) && steered != guidance::AngleSet::aerodynamic) ||
         (in(kInertialAerodynamicAngles, variable) && steered != guidance::AngleSet::inertial_aerodynamic);
}

bool is_unsteered_euler_angle(const FlightModel& model, VariableId variable) {
  const std::optional<guidance::AngleSet> steered = steered_angle_set(model);
  return (in(kInertialEuler, variable) && steered != guidance::AngleSet::inertial_euler) ||
         (in(kRelativeEuler, variable) && steered != guidance::AngleSet::relative_euler);
}

AuxiliaryGroups auxiliary_groups_of(const FlightModel& model, VariableId variable) {
  if (const std::optional<PeakDefinition> peak = peak_definition(variable)) return auxiliary_groups_of(model, peak->of);
  if (is_deck_variable(variable)) {  // a user variable: what its operands need
    AuxiliaryGroups g;
    if (model.user_variables)
      for (const UserFormula& f : model.user_variables->formulas)
        if (f.id == variable)
          for (VariableId operand : f.operands) g |= auxiliary_groups_of(model, operand);
    return g;
  }
  const std::string_view category = variable_info(variable).category;
  const AttitudeOutputs attitude = auxiliary_attitude(model);
  AuxiliaryGroups g;
  g.position = std::ranges::find(kLatitudesLongitudes, variable) != kLatitudesLongitudes.end();
  g.heading = std::ranges::find(kHeadings, variable) != kHeadings.end();
  g.apsides = variable == variable_id("ALTA") || variable == variable_id("ALTP");
  g.orbit = category == "orbit" && !g.apsides;
  g.geodesic = variable == variable_id("GDSRNG") || variable == variable_id("GDSAZ");
  g.range = category == "range" && !g.geodesic;
  g.attitude = (attitude.aerodynamic && is_unsteered_aerodynamic_angle(model, variable)) ||
               (attitude.euler && is_unsteered_euler_angle(model, variable));
  g.tracking = category == "tracking";
  g.impact = category == "impact";
  g.sun = category == "sun";
  g.target = category == "target" && !written_by_target_derivative(variable);
  g.attitude_rates = std::ranges::find(kAttitudeAngleRates, variable) != kAttitudeAngleRates.end() ||
                     (in(kBodyRates, variable) && steered_angle_set(model).has_value());
  g.velocity_margin = variable == kVelocityMargin || variable == kMarginRequired || variable == kExcessVelocity;
  g.frames = category == "frames";
  return g;
}

void evaluate_auxiliary(const FlightModel& model, std::span<const double> x, VariableValues& values,
                        const AuxiliaryGroups& groups) {
  const double t = values[kTime];
  const Vec3 r_I = components(values, kPosition);
  const Vec3 v_I = components(values, kVelocity);
  const Mat3 C_GI = math::make_C_GI(r_I);
  // Latitudes and longitudes (Eqs. IV-1, VII-7): the exact geodetic latitude of the normal.
  std::optional<planet::PlanetPosition> where;
  if (groups.position || groups.range || groups.geodesic)
    where = planet::planet_position(model.spheroid, model.planet.rotation_rate_rad_s, r_I, t);

  if (groups.position) {
    values[variable_id("GDLAT")] = where->geodetic_lat_rad;
    values[variable_id("GCLAT")] = where->geocentric_lat_rad;
    values[variable_id("LONG")] = where->relative_lon_rad;
    values[variable_id("LONGI")] = math::wrap_two_pi(where->inertial_lon_rad);
  }

  // Flight-path angles and azimuths of the three velocities (Eq. VII-7).
  if (groups.heading) {
    const Vec3 u_r = r_I / values[kRadius];
    set_heading(values, v_I, u_r, C_GI, variable_id("GAMMAI"), variable_id("AZVELI"));
    set_heading(values, components(values, kRelativeVelocity), u_r, C_GI, variable_id("GAMMAR"), variable_id("AZVELR"));
    set_heading(values, components(values, kAirVelocity), u_r, C_GI, variable_id("GAMMAA"), variable_id("AZVELA"));
  }

  // Conic calculations (Eq. VII-1). The apsis altitudes are above the surface below the perigee
  // (h_p = r_p - R_s(phi_p), h_a = r_a - R_s(phi_p)); an oblate spheroid's radius is the same at
  // -phi_p, below the apogee.
  if (groups.orbit) {
    const orbit::ConicElements conic = orbit::conic_elements(r_I, v_I, model.planet.mu_m3_s2);
    orbit::set_conic_variables(conic, values);
    const double surface_m = model.spheroid.surface_radius_from_sin_lat_m(conic.u_perigee_I.z());
    values[variable_id("ALTP")] = conic.perigee_radius_m - surface_m;
    values[variable_id("ALTA")] = conic.apogee_radius_m - surface_m;
  } else if (groups.apsides) {
    const orbit::Apsides apsides = orbit::apsides(r_I, v_I, model.planet.mu_m3_s2);
    const double surface_m = model.spheroid.surface_radius_from_sin_lat_m(apsides.sin_perigee_latitude);
    values[variable_id("ALTP")] = apsides.perigee_radius_m - surface_m;
    values[variable_id("ALTA")] = apsides.apogee_radius_m - surface_m;
  }

  // Dot-product downrange (p. VII-2): the angle between the initial and the current position in
  // the planet-fixed frame, times the mean of the surface radii below them.
  if (groups.range) {
    const Vec3 r_E = math::make_C_EI(model.planet.rotation_rate_rad_s, t) * r_I;
    const Vec3& r0_E = model.auxiliary.range.initial_position_E_m;
    const double angle = std::atan2(r0_E.cross(r_E).norm(), r0_E.dot(r_E));
    const double r0 = r0_E.norm();
    const double surface0_m = r0 > 0.0 ? model.spheroid.surface_radius_from_sin_lat_m(r0_E.z() / r0)
                                       : model.spheroid.equatorial_radius_m();
    values[variable_id("DPRNG1")] = 0.5 * (surface0_m + values[kSurfaceRadius]) * angle;
    set_great_circle_range(model, *where, values);
  }
  if (groups.geodesic) set_geodesic_range(model, *where, values);

  // The attitude outputs the derivative did not need, from its body axes [IB].
  if (groups.attitude) {
    const Mat3 C_AG = velocity_frame_C_AG(C_GI * components(values, kAirVelocity));
    evaluate_unsteered_attitude(model, body_axes_C_BI(values), C_GI, C_AG, auxiliary_attitude(model), values);
  }
  if (groups.tracking) set_tracking(model, values);
  if (groups.impact) set_impact(model, values);
  if (groups.sun) set_sun(model, values);
  if (groups.target) set_target(model, values);
  if (groups.attitude_rates) set_attitude_rates(model, x, values);
  if (groups.velocity_margin) set_velocity_margin(model, values);
  if (groups.frames) set_frames(model, C_GI, values);
}

}  // namespace openpost::dynamics
