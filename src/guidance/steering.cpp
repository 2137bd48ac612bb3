#include "openpost/guidance/steering.hpp"

#include "openpost/math/frames.hpp"
#include "openpost/math/same_bits.hpp"

namespace openpost::guidance {

std::array<double, 3> commanded_angles(const AngularSteering& steering, const VariableValues& values) {
  return {commanded_angle(steering.channels[0], values), commanded_angle(steering.channels[1], values),
          commanded_angle(steering.channels[2], values)};
}

namespace {

Mat3 attitude_C_BI(AngleSet set, const std::array<math::CosSin, 3>& cs, const ReferenceFrames& frames) {
  switch (set) {
    case AngleSet::aerodynamic:  // channels alpha, beta, bank
      return math::make_C_BA(cs[2], cs[1], cs[0]) * frames.C_AG * frames.C_GI;
    case AngleSet::inertial_euler:  // roll, yaw, pitch
      return math::make_C_BL(cs[0], cs[1], cs[2]) * frames.C_LI;
    case AngleSet::relative_euler:  // yaw, pitch, roll
      return math::make_C_BG(cs[0], cs[1], cs[2]) * frames.C_GI;
    case AngleSet::inertial_aerodynamic:  // alpha, beta, bank about the inertial velocity (Fig. III-8)
      return math::make_C_BA(cs[2], cs[1], cs[0]) * frames.C_AG_inertial * frames.C_GI;
  }
  return Mat3::Identity();
}

}  // namespace

Mat3 attitude_C_BI(AngleSet set, const std::array<double, 3>& angles, const ReferenceFrames& frames) {
  return attitude_C_BI(set, {math::cos_sin(angles[0]), math::cos_sin(angles[1]), math::cos_sin(angles[2])}, frames);
}

Mat3 attitude_C_BI(const AngularSteering& steering, const std::array<double, 3>& angles,
                   const ReferenceFrames& frames) {
  std::array<math::CosSin, 3> cs;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::optional<KnownAngle>& known = steering.constant_angles[k];
    cs[k] = known && math::same_bits(known->rad, angles[k]) ? known->cs : math::cos_sin(angles[k]);
  }
  return attitude_C_BI(steering.set, cs, frames);
}

void remember_constant_angles(AngularSteering& steering) {
  for (std::size_t k = 0; k < 3; ++k) {
    const auto* polynomial = std::get_if<PolynomialLaw>(&steering.channels[k]);
    const bool constant = polynomial && polynomial->coefficients[1] == 0.0 && polynomial->coefficients[2] == 0.0 &&
                          polynomial->coefficients[3] == 0.0;
    steering.constant_angles[k] = std::nullopt;
    if (constant) {
      const double rad = polynomial->coefficients[0];
      steering.constant_angles[k] = KnownAngle{.rad = rad, .cs = math::cos_sin(rad)};
    }
  }
}

namespace {

Vec3 polynomials_at(const std::array<PolynomialLaw, 3>& laws, const VariableValues& values) {  // Eq. V-45
  return {laws[0].at(values[laws[0].argument]), laws[1].at(values[laws[1].argument]),
          laws[2].at(values[laws[2].argument])};
}

}  // namespace

Vec3 commanded_body_rates(const RateSteering& steering, const VariableValues& values) {
  return polynomials_at(steering.body_rates, values);
}

Vec3 commanded_angle_rates(const RateSteering& steering, const VariableValues& values) {
  return polynomials_at(steering.angle_rates, values);
}

std::array<VariableId, 3> angle_variables(AngleSet set) {
  switch (set) {
    case AngleSet::aerodynamic: return {variable_id("ALPHA"), variable_id("BETA"), variable_id("BNKANG")};
    case AngleSet::inertial_euler: return {variable_id("ROLI"), variable_id("YAWI"), variable_id("PITI")};
    case AngleSet::relative_euler: return {variable_id("YAWR"), variable_id("PITR"), variable_id("ROLR")};
    case AngleSet::inertial_aerodynamic: return {variable_id("ALPHAI"), variable_id("BETAI"), variable_id("BNKANI")};
  }
  return {};
}

}  // namespace openpost::guidance
