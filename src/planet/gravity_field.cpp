#include "openpost/planet/gravity_field.hpp"

namespace openpost::planet {

namespace {

void throw_first_error(const Diagnostics& problems) {
  if (problems.has_errors()) throw DiagnosticError(problems.items().front());
}

struct FieldFactory {
  const PlanetConstants& planet;

  GravityField operator()(const PointMassGravitySettings&) const {
    return PointMassField{.mu_m3_s2 = planet.mu_m3_s2};
  }

  GravityField operator()(const ZonalGravitySettings& s) const {
    return ZonalField{.mu_m3_s2 = planet.mu_m3_s2,
                      .reference_radius_m = planet.equatorial_radius_m,
                      .j2 = planet.j2,
                      .j3 = s.max_degree >= 3 ? planet.j3 : 0.0,
                      .j4 = s.max_degree >= 4 ? planet.j4 : 0.0};
  }
};

}  // namespace

GravityField make_gravity_field(const GravitySettings& settings, const PlanetConstants& planet) {
  throw_first_error(validate(settings));
  throw_first_error(validate(planet));
  return std::visit(FieldFactory{planet}, settings);
}

}  // namespace openpost::planet
