#pragma once
// What an atmosphere is made from (STYLE.md P2): plain aggregates with SI field names that the
// deck binder fills in and tests build directly. The variant's alternatives are in the order of
// the deck names ATMOS = 'NONE' | 'US1962' | 'US1976' | 'PATRICK1963' | 'EXPONENTIAL' | 'TABLE'
// (factory.hpp maps one to the other). make_atmosphere validates and builds.

#include <optional>
#include <variant>

#include "openpost/atmosphere/altitude_range.hpp"
#include "openpost/atmosphere/gas.hpp"
#include "openpost/math/table_spec.hpp"

namespace openpost::atmosphere {

// ATMOS = 'NONE': vacuum (zero pressure, density, temperature, speed of sound).
struct NoAtmosphereSettings {};

// How the 1962 standard is continued above 90 km geometric (below, both are the same layers).
enum class Us1962Thermosphere {
  // POST (manual p. IV-7, Table IV-1): T_M linear in geopotential altitude between the corner
  // points of Table IV-1, with the table's base pressures; constant molecular weight.
  post_table_iv1,
  // The 1962 standard itself: T_M linear in geometric altitude, gravity g0 (r0/(r0+Z))^2.
  standard_geometric,
};

// ATMOS = 'US1962' (Eq. IV-6 to IV-10).
struct Us1962Settings {
  Us1962Thermosphere thermosphere = Us1962Thermosphere::post_table_iv1;
  // R of Eq. IV-6. POST uses the planet's mean radius (RE + RP)/2 (6367.47 km for Fisher 1960);
  // the standard and its published tables use r0 = 6356.766 km, the default.
  double geopotential_radius_m = kStandardEarthRadius_m;
  // Below the floor, -5 km (the 1962 standard's lowest altitude; Table IV-1 starts at sea level);
  // above 700 km the model is isothermal by definition (Table IV-1's last L_MB = 0): no ceiling.
  AltitudeOutside outside = AltitudeOutside::clamp;
};

// The sea-level constants the 1976 standard's 0-86 km layers are evaluated with (ATM76).
enum class Us1976Constants {
  // The standard's SI definition: P0 = 101325 Pa, R = R*/M0, g0 = 9.80665 m/s^2.
  si,
  // Its English-unit tables' rounded values: P0 = 2116.22 lbf/ft^2, rho0 = 0.0023769 slug/ft^3
  // (so R = P0 / (rho0 T0)), g0 = 32.17405 ft/s^2: how many US simulations evaluate it, NESC's
  // check-case SIM 05 among them (1.1 to 4.2 ppm denser than the SI definition below 30 000 ft).
  english_tables,
};

// ATMOS = 'US1976': the 1976 standard, 0-86 km layers and the 86-1000 km thermosphere.
struct Us1976Settings {
  Us1976Constants constants = Us1976Constants::si;
  // Below the floor, -5 km (the standard's lowest altitude); above 1000 km the model continues
  // isothermally (us1976_thermosphere.hpp): no ceiling.
  AltitudeOutside outside = AltitudeOutside::clamp;
};

// ATMOS = 'PATRICK1963': the 1963 Patrick AFB reference atmosphere (Eq. IV-11 to IV-15),
// reconstructed as docs/atmosphere.md describes.
struct Patrick1963Settings {
  // Below the floor, sea level (the table's first level); above 700 km the model is isothermal by
  // definition (Eq. IV-11 region 4): no ceiling.
  AltitudeOutside outside = AltitudeOutside::clamp;
};

// ATMOS = 'EXPONENTIAL': rho = rho0 exp(-(h - h0)/H).
struct ExponentialSettings {
  double reference_density_kg_m3 = 1.225;  // rho0 (the benchmarks' 1.225 kg/m^3)
  double scale_height_m = 7200.0;          // H (the Delta III benchmark's 7200 m)
  double reference_altitude_m = 0.0;       // h0
  // Isothermal temperature. Unset: g0 H M / R*, the temperature at which this density profile
  // is in hydrostatic equilibrium, so that p = rho g0 H.
  std::optional<double> temperature_K;
  std::optional<double> speed_of_sound_m_s;  // unset: (gamma R* T / M)^(1/2)
  double gamma = kAirSpecificHeatRatio;
  double molecular_weight_kg_kmol = kSeaLevelMolecularWeight_kg_kmol;
  SutherlandConstants sutherland;
};

// ATMOS = 'TABLE' (Eq. IV-5): tables of one argument, the altitude in metres, values in SI.
// Density and speed of sound follow from the gas law when their tables are not given.
struct TableAtmosphereSettings {
  math::TableSpec pressure_Pa;
  math::TableSpec temperature_K;
  std::optional<math::TableSpec> density_kg_m3;
  std::optional<math::TableSpec> speed_of_sound_m_s;
  double gamma = kAirSpecificHeatRatio;
  double molecular_weight_kg_kmol = kSeaLevelMolecularWeight_kg_kmol;
  SutherlandConstants sutherland;
};

using AtmosphereSettings = std::variant<NoAtmosphereSettings, Us1962Settings, Us1976Settings, Patrick1963Settings,
                                        ExponentialSettings, TableAtmosphereSettings>;

}  // namespace openpost::atmosphere
