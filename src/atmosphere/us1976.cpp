#include "openpost/atmosphere/us1976.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "openpost/atmosphere/gas.hpp"
#include "openpost/core/units.hpp"

namespace openpost::atmosphere {

namespace {

constexpr double kThermosphereBase_m = 86000.0;  // geometric; H = 84.852 km'
constexpr double kMolecularWeightVaries_m = 80000.0;

// The English tables' rounded sea-level values (Us1976Constants::english_tables).
constexpr double kEnglishSeaLevelPressure_Pa = 2116.22 * kPoundForce_N / (kFoot_m * kFoot_m);
constexpr double kEnglishSeaLevelDensity_kg_m3 = 0.0023769 * kSlug_kg / (kFoot_m * kFoot_m * kFoot_m);
constexpr double kEnglishGravity_m_s2 = 32.17405 * kFoot_m;

struct SeaLevel {
  double pressure_Pa;
  double gas_constant_J_kg_K;
  double gravity_m_s2;
};

SeaLevel sea_level(Us1976Constants constants) {
  if (constants == Us1976Constants::english_tables)
    return {kEnglishSeaLevelPressure_Pa,
            kEnglishSeaLevelPressure_Pa / (kEnglishSeaLevelDensity_kg_m3 * kSeaLevelTemperature_K),
            kEnglishGravity_m_s2};
  return {kSeaLevelPressure_Pa, kGasConstant_J_kmol_K / kSeaLevelMolecularWeight_kg_kmol, kStandardGravity_m_s2};
}

// The 1976 standard's defining layers (us1976_layers.csv, numerical_data.md 3.2): H_b (km'), T_M,b (K), L_b (K/km'). The base
// pressures follow from P0 by the hydrostatic equation (they equal the published values to all
// printed digits, numerical_data.md 3.2).
GeopotentialLayers make_layers(const SeaLevel& sea) {
  constexpr std::array<std::array<double, 3>, 8> rows{{{0.0, 288.15, -6.5},
                                                       {11.0, 216.65, 0.0},
                                                       {20.0, 216.65, 1.0},
                                                       {32.0, 228.65, 2.8},
                                                       {47.0, 270.65, 0.0},
                                                       {51.0, 270.65, -2.8},
                                                       {71.0, 214.65, -2.0},
                                                       {84.852, 186.946, 0.0}}};
  std::vector<LayerBase> bases;
  for (const auto& [base_km, temperature_K, lapse_K_km] : rows) {
    bases.push_back({base_km * 1000.0, temperature_K, lapse_K_km / 1000.0, 0.0});
  }
  bases.front().pressure_Pa = sea.pressure_Pa;
  return GeopotentialLayers::chained(std::move(bases), sea.gravity_m_s2 / sea.gas_constant_J_kg_K);
}

// 1976 report Table 8: M/M0 from 80 to 86 km geometric, every 0.5 km, linear between.
math::Table1D make_molecular_weight_ratio() {
  math::TableSpec spec;
  spec.name = "US1976 M/M0";
  spec.argument_names = {"ALTITO"};
  spec.outside = math::OutOfRange::clamp;
  spec.breakpoints = {{80.0e3, 80.5e3, 81.0e3, 81.5e3, 82.0e3, 82.5e3, 83.0e3, 83.5e3, 84.0e3, 84.5e3, 85.0e3,
                       85.5e3, 86.0e3}};
  spec.values = {1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870,
                 0.999829, 0.999786, 0.999741, 0.999694, 0.999641, 0.999579};
  return math::Table1D::from_spec(spec);
}

}  // namespace

Us1976Atmosphere::Us1976Atmosphere(Us1976Constants constants, AltitudeOutside outside)
    : Atmosphere("US1976", AltitudeRange{.floor_m = kUs1976Floor_m}, outside),
      gas_constant_J_kg_K_(sea_level(constants).gas_constant_J_kg_K),
      layers_(make_layers(sea_level(constants))),
      molecular_weight_ratio_(make_molecular_weight_ratio()) {}

AtmosphereState Us1976Atmosphere::evaluate(double requested_altitude_m) const {
  const double altitude_m = admitted_altitude_m(requested_altitude_m);
  if (altitude_m >= kThermosphereBase_m) return thermosphere_.evaluate(altitude_m);
  const TemperaturePressure tp = layers_.at(geopotential_altitude_m(altitude_m));  // T_M and p
  const double ratio = altitude_m > kMolecularWeightVaries_m ? molecular_weight_ratio_.interpolate({altitude_m}) : 1.0;
  const double temperature = tp.temperature_K * ratio;  // kinetic T = T_M M / M0
  // rho and the speed of sound depend on T/M = T_M/M0 only (Eq. IV-9 with R = R*/M0).
  const double RT = gas_constant_J_kg_K_ * tp.temperature_K;
  return {tp.pressure_Pa, tp.pressure_Pa / RT, temperature, std::sqrt(kAirSpecificHeatRatio * RT),
          sutherland_viscosity_Pa_s(temperature)};
}

}  // namespace openpost::atmosphere
