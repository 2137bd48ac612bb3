#include "openpost/planet/planet_constants.hpp"

#include <cmath>
#include <string_view>
#include <utility>

#include "openpost/planet/messages.hpp"

namespace openpost::planet {

namespace {

struct NamedValue {
  std::string_view symbol;  // the manual's symbol, which is also the deck override's name
  double value;
};

}  // namespace

Diagnostics validate(const PlanetConstants& planet) {
  Diagnostics out;
  const NamedValue all[] = {
      {"RE", planet.equatorial_radius_m},
      {"RP", planet.polar_radius_m},
      {"OMEGA", planet.rotation_rate_rad_s},
      {"MU", planet.mu_m3_s2},
      {"J2", planet.j2},
      {"J3", planet.j3},
      {"J4", planet.j4},
  };
  for (const NamedValue& v : all)
    if (!std::isfinite(v.value))
      out.add(make_diagnostic(messages::planet_value_not_finite, v.symbol, v.value));

  const NamedValue positive[] = {
      {"RE", planet.equatorial_radius_m}, {"RP", planet.polar_radius_m}, {"MU", planet.mu_m3_s2}};
  for (const NamedValue& v : positive) {
    if (v.value > 0.0 || !std::isfinite(v.value)) continue;  // non-finite: reported above
    Diagnostic d = make_diagnostic(messages::planet_value_not_positive, v.symbol, v.value,
                                   v.symbol == "MU" ? "m^3/s^2" : "m");
    d.expected = "a value > 0";
    out.add(std::move(d));
  }

  if (std::isfinite(planet.polar_radius_m) && std::isfinite(planet.equatorial_radius_m) &&
      planet.polar_radius_m > planet.equatorial_radius_m) {
    Diagnostic d = make_diagnostic(messages::planet_polar_radius_exceeds_equatorial,
                                   planet.polar_radius_m, planet.equatorial_radius_m);
    d.expected = "RP <= RE";
    out.add(std::move(d));
  }
  return out;
}

}  // namespace openpost::planet
