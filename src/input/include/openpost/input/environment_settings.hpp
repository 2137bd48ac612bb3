#pragma once
// A phase's environment from its deck inputs (STYLE.md P2): the planet (PLANET and its overrides
// RE RP OMEGA MU J2 J3 J4), the gravity model (GRAV), the atmosphere (ATMOS and its inputs) and
// the winds (WINDN WINDE WINDD, or WINDS WINDAZ WINDD, with WINDAB and WNDSCL), as the models' own
// settings, and the density scale factor ATMSCL.

#include <optional>

#include "openpost/atmosphere/settings.hpp"
#include "openpost/atmosphere/wind.hpp"
#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck.hpp"
#include "openpost/planet/gravity_settings.hpp"
#include "openpost/planet/planet_constants.hpp"

namespace openpost::input {

struct EnvironmentSettings {
  planet::PlanetConstants planet;
  planet::GravitySettings gravity;
  atmosphere::AtmosphereSettings atmosphere;
  atmosphere::WindSettings wind;
  double density_scale = 1.0;  // ATMSCL: multiplies the atmosphere's density (FlightModel::density_scale)
};

// The settings of `phase`, or nothing with every problem appended to `out` (each at the input
// that causes it): a model's missing input, two forms of the wind, an atmosphere table whose
// argument is not ALTITO, a planet the models cannot fly, a scale factor not > 0 (set by a search
// or a dispersion: the deck reader checks the deck's own).
// The check's warnings on a phase's environment inputs (deck validation calls it once per phase
// whose group sets them, after environment_settings accepted them): PLANET_SPHERE_NOT_ROUND.
void check_environment(const Deck& deck, const Phase& phase, Diagnostics& out);

[[nodiscard]] std::optional<EnvironmentSettings> environment_settings(const Deck& deck, const Phase& phase,
                                                                      Diagnostics& out);

}  // namespace openpost::input
