#include "openpost/atmosphere/us1976_thermosphere.hpp"

#include <cmath>
#include <vector>

#include "openpost/atmosphere/gas.hpp"

namespace openpost::atmosphere {

namespace {

// The 1976 standard's thermosphere constants (numerical_data.md 3.4): T7 to T10 at Z7 to Z10.
constexpr double kZ7_m = 86000.0, kZ8_m = 91000.0, kZ9_m = 110000.0, kZ10_m = 120000.0;
constexpr double kT7_K = 186.8673;                                  // isothermal 86-91 km
constexpr double kTc_K = 263.1905, kA_K = -76.3232, kSmallA_m = -19942.9;  // elliptical 91-110 km
constexpr double kT9_K = 240.0, kLapse9_K_m = 12.0e-3;              // linear 110-120 km
constexpr double kT10_K = 360.0, kTinf_K = 1000.0;                  // exponential above 120 km
constexpr double kLambda_1_m = kLapse9_K_m / (kTinf_K - kT10_K);    // 0.01875 /km

math::Table1D make_column(std::span<const Us1976TableRow> rows, const char* name, bool logarithm,
                          double Us1976TableRow::*field) {
  math::TableSpec spec;
  spec.name = name;
  spec.argument_names = {"ALTITO"};
  spec.interpolation = math::Interpolation::cubic;
  spec.outside = math::OutOfRange::clamp;  // evaluate() handles altitudes above the table itself
  spec.breakpoints.emplace_back();
  for (const Us1976TableRow& row : rows) {
    spec.breakpoints[0].push_back(row.altitude_m);
    spec.values.push_back(logarithm ? std::log(row.*field) : row.*field);
  }
  return math::Table1D::from_spec(spec);
}

}  // namespace

Us1976Thermosphere::Us1976Thermosphere(std::span<const Us1976TableRow> rows)
    : log_pressure_(make_column(rows, "US1976 ln p", true, &Us1976TableRow::pressure_Pa)),
      molecular_weight_(make_column(rows, "US1976 M", false, &Us1976TableRow::molecular_weight_kg_kmol)),
      top_altitude_m_(rows.back().altitude_m) {}

double Us1976Thermosphere::temperature_K(double z) {
  if (z <= kZ8_m) return kT7_K;
  if (z <= kZ9_m) {
    const double s = (z - kZ8_m) / kSmallA_m;
    return kTc_K + kA_K * std::sqrt(1.0 - s * s);
  }
  if (z <= kZ10_m) return kT9_K + kLapse9_K_m * (z - kZ9_m);
  const double xi = (z - kZ10_m) * (kStandardEarthRadius_m + kZ10_m) / (kStandardEarthRadius_m + z);
  return kTinf_K - (kTinf_K - kT10_K) * std::exp(-kLambda_1_m * xi);
}

AtmosphereState Us1976Thermosphere::evaluate(double altitude_m) const {
  const double z = altitude_m < kZ7_m ? kZ7_m : altitude_m;
  const double temperature = temperature_K(z);
  const double top = z < top_altitude_m_ ? z : top_altitude_m_;
  const double molecular_weight = molecular_weight_.interpolate({top});
  double pressure = std::exp(log_pressure_.interpolate({top}));
  if (z > top_altitude_m_) {  // isothermal at the top's M with g = g0 (r0/(r0 + Z))^2
    const double r0 = kStandardEarthRadius_m;
    const double k = kStandardGravity_m_s2 * molecular_weight / (kGasConstant_J_kmol_K * temperature);
    pressure *= std::exp(-k * r0 * r0 * (1.0 / (r0 + top_altitude_m_) - 1.0 / (r0 + z)));
  }
  return {pressure, gas_density_kg_m3(pressure, temperature, molecular_weight), temperature,
          speed_of_sound_m_s(temperature, molecular_weight), sutherland_viscosity_Pa_s(temperature)};
}

}  // namespace openpost::atmosphere
