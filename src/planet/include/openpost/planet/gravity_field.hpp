#pragma once
// A gravitational field ready to evaluate: a closed set of alternatives held by value in a
// std::variant, evaluated through std::visit (no virtual call, no allocation: the equations of
// motion call it at every stage of every step). make_gravity_field is the factory from settings.
//
// Adding a model (a spherical-harmonic field of arbitrary degree and order, say): a settings
// struct in gravity_settings.hpp, a field struct with potential_m2_s2/acceleration_I overloads
// beside zonal_gravity.hpp, one alternative in each variant and one branch in the factory. The
// compiler then finds every visit that does not handle it. docs/planet.md explains the choice.

#include <variant>

#include "openpost/core/linear_algebra.hpp"
#include "openpost/planet/gravity_settings.hpp"
#include "openpost/planet/planet_constants.hpp"
#include "openpost/planet/zonal_gravity.hpp"

namespace openpost::planet {

using GravityField = std::variant<PointMassField, ZonalField>;

// The field that `settings` describes for `planet` (its MU, RE as the reference radius, J2-J4 up
// to the degree asked for). Throws DiagnosticError with the first problem if validate(settings)
// or validate(planet) reports one: settings are validated before models are built.
[[nodiscard]] GravityField make_gravity_field(const GravitySettings& settings,
                                              const PlanetConstants& planet);

// The gravitational potential U (positive, m^2/s^2) at r_I, Eq. IV-2.
[[nodiscard]] inline double gravity_potential_m2_s2(const GravityField& field, const Vec3& r_I) {
  return std::visit([&r_I](const auto& f) { return potential_m2_s2(f, r_I); }, field);
}

// The gravitational acceleration g_I = grad U (m/s^2) at r_I, Eq. IV-3; no centrifugal term.
[[nodiscard]] inline Vec3 gravity_acceleration_I(const GravityField& field, const Vec3& r_I) {
  return std::visit([&r_I](const auto& f) { return acceleration_I(f, r_I); }, field);
}

}  // namespace openpost::planet
