#pragma once
// Named planets (deck PLANET = 'FISHER1960' | 'SMITHSONIAN' | 'WGS84' | 'SPHERE'). Values are
// stored exactly as their sources give them, in the sources' units, and converted to SI here with
// the exact foot (0.3048 m). docs/planet.md gives every source and the alternatives not chosen.

#include <optional>
#include <span>
#include <string_view>

#include "openpost/core/units.hpp"
#include "openpost/planet/planet_constants.hpp"

namespace openpost::planet {

inline constexpr double kCubicFoot_m3 = kFoot_m * kFoot_m * kFoot_m;

// POST's preloaded default, the "1960 Fisher Earth model" (manual Section IV, p. IV-1):
// RE = 2.0925741e7 ft, RP = 2.0855590e7 ft, OMEGA = 7.29211e-5 rad/s, MU = 1.4076539e16 ft^3/s^2,
// J2 = 1.0823e-3, J3 = J4 = 0.
inline constexpr PlanetConstants kFisher1960{
    .equatorial_radius_m = 2.0925741e7 * kFoot_m,
    .polar_radius_m = 2.0855590e7 * kFoot_m,
    .rotation_rate_rad_s = 7.29211e-5,
    .mu_m3_s2 = 1.4076539e16 * kCubicFoot_m3,
    .j2 = 1.0823e-3,
    .j3 = 0.0,
    .j4 = 0.0,
};

// The manual's "Smithsonian Earth model" inputs (Section IV, p. IV-1). RP is read as
// 2.085550242e7 ft (1/f = 298.255); the OCR text's "2.08550242" drops a digit (docs/planet.md).
inline constexpr PlanetConstants kSmithsonian{
    .equatorial_radius_m = 2.092566273e7 * kFoot_m,
    .polar_radius_m = 2.085550242e7 * kFoot_m,
    .rotation_rate_rad_s = 7.29211515e-5,
    .mu_m3_s2 = 1.407645794e16 * kCubicFoot_m3,
    .j2 = 1.082639e-3,
    .j3 = -2.565e-6,
    .j4 = -1.608e-6,
};

// WGS 84 (NIMA TR8350.2, 3rd ed.): a, 1/f, GM and omega are the defining constants. J2 is the
// value the NESC check-cases use, -sqrt(5) * Cbar_2,0 of the WGS 84 ellipsoid rounded to 12
// digits; J3 = J4 = 0 (the NESC cases fly J2 only).
inline constexpr double kWgs84InverseFlattening = 298.257223563;
inline constexpr PlanetConstants kWgs84{
    .equatorial_radius_m = 6378137.0,
    .polar_radius_m = 6378137.0 * (1.0 - 1.0 / kWgs84InverseFlattening),
    .rotation_rate_rad_s = 7.292115e-5,
    .mu_m3_s2 = 3.986004418e14,
    .j2 = 0.00108262982,
    .j3 = 0.0,
    .j4 = 0.0,
};

// A round, non-rotating Earth with WGS 84's GM, as NESC check-case 4 flies: the radius is the
// WGS 84 sphere of equal area, R2 = 6 371 007.1809 m (NIMA TR8350.2, table 3.3).
inline constexpr PlanetConstants kSphere{
    .equatorial_radius_m = 6371007.1809,
    .polar_radius_m = 6371007.1809,
    .rotation_rate_rad_s = 0.0,
    .mu_m3_s2 = 3.986004418e14,
    .j2 = 0.0,
    .j3 = 0.0,
    .j4 = 0.0,
};

// The preset names, in the order docs/planet.md lists them; the first is POST's default.
[[nodiscard]] std::span<const std::string_view> planet_preset_names();

// The preset called `name` (ASCII case-insensitive, as deck names are), if there is one.
[[nodiscard]] std::optional<PlanetConstants> planet_preset(std::string_view name);

}  // namespace openpost::planet
