#include "openpost/atmosphere/patrick1963.hpp"

#include "thermosphere_1962.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "openpost/atmosphere/gas.hpp"

namespace openpost::atmosphere {

namespace {

constexpr double kPa_per_mb = 100.0;
constexpr double kGasConstantAir_J_kg_K = kGasConstant_J_kmol_K / kSeaLevelMolecularWeight_kg_kmol;  // R*/M0
// Eq. IV-11: g M0 r^2 / R* (K m) and r (m) of the hydrostatic exponent above 83 km.
constexpr double kGravityConstant_K_m = 1.373301523e12;
constexpr double kRadius_m = 6344860.0;
constexpr double kSpeedOfSoundFactor = 20.046707;  // Eq. IV-15, m/s per K^(1/2)
constexpr double kRegion3Base_m = 83004.0;         // Eq. IV-11, IV-12
constexpr double kRegion3Temperature_K = 180.65;   // Eq. IV-12 region 3


math::Table1D make_log_column(std::span<const Patrick1963Row> rows, const char* name, bool pressure) {
  math::TableSpec spec;
  spec.name = name;
  spec.argument_names = {"ALTITO"};
  spec.interpolation = math::Interpolation::cubic;
  spec.outside = math::OutOfRange::extrapolate;  // never used: evaluate() admits the table's range and takes over above
  spec.breakpoints.emplace_back();
  for (const Patrick1963Row& row : rows) {
    spec.breakpoints[0].push_back(row.altitude_m);
    spec.values.push_back(std::log(pressure ? row.pressure_mb * kPa_per_mb : row.density_kg_m3));
  }
  return math::Table1D::from_spec(spec);
}

GeometricLayers make_upper_layers(const Patrick1963Row& top) {
  const double top_pressure = top.pressure_mb * kPa_per_mb;
  const double top_temperature = top_pressure / (top.density_kg_m3 * kGasConstantAir_J_kg_K);
  std::vector<LayerBase> bases;
  // The reconstructed bridge: T linear from the table's top to region 3's 180.65 K.
  bases.push_back({top.altitude_m, top_temperature,
                   (kRegion3Temperature_K - top_temperature) / (kRegion3Base_m - top.altitude_m), top_pressure});
  bases.push_back({kRegion3Base_m, kRegion3Temperature_K, 0.0, 0.0});
  const std::vector<LayerBase> above_90_km = detail::thermosphere_1962_layers();  // Table IV-3
  bases.insert(bases.end(), above_90_km.begin(), above_90_km.end());
  return GeometricLayers(std::move(bases), kRadius_m, kGravityConstant_K_m / (kRadius_m * kRadius_m));
}

AtmosphereState state(double pressure, double density, double temperature) {
  return {pressure, density, temperature, kSpeedOfSoundFactor * std::sqrt(temperature),
          sutherland_viscosity_Pa_s(temperature)};
}

}  // namespace

Patrick1963Atmosphere::Patrick1963Atmosphere(std::span<const Patrick1963Row> rows, AltitudeOutside outside)
    : Atmosphere("PATRICK1963", AltitudeRange{.floor_m = rows.front().altitude_m}, outside),
      log_pressure_(make_log_column(rows, "PATRICK1963 ln p", true)),
      log_density_(make_log_column(rows, "PATRICK1963 ln rho", false)),
      table_top_m_(rows.back().altitude_m),
      upper_(make_upper_layers(rows.back())) {}

AtmosphereState Patrick1963Atmosphere::evaluate(double requested_altitude_m) const {
  const double altitude_m = admitted_altitude_m(requested_altitude_m);
  if (altitude_m <= table_top_m_) {
    const double pressure = std::exp(log_pressure_.interpolate({altitude_m}));
    const double density = std::exp(log_density_.interpolate({altitude_m}));
    return state(pressure, density, pressure / (density * kGasConstantAir_J_kg_K));
  }
  const TemperaturePressure tp = upper_.at(altitude_m);
  return state(tp.pressure_Pa, gas_density_kg_m3(tp.pressure_Pa, tp.temperature_K), tp.temperature_K);  // Eq. IV-13
}

}  // namespace openpost::atmosphere
