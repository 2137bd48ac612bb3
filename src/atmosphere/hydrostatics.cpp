#include "openpost/atmosphere/hydrostatics.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "openpost/atmosphere/gas.hpp"

namespace openpost::atmosphere {

namespace {

// Eq. IV-8 within one geopotential layer, dH above its base; `constant` is g0/R (K/m).
double geopotential_pressure(const LayerBase& b, double dH, double constant) {
  if (b.lapse_K_m == 0.0) return b.pressure_Pa * std::exp(-constant * dH / b.temperature_K);
  const double temperature = b.temperature_K + b.lapse_K_m * dH;
  return b.pressure_Pa * std::pow(b.temperature_K / temperature, constant / b.lapse_K_m);
}

}  // namespace

std::size_t layer_index(std::span<const LayerBase> bases, double altitude) {
  const auto above = std::upper_bound(bases.begin() + 1, bases.end(), altitude,
                                      [](double a, const LayerBase& b) { return a < b.altitude_m; });
  return static_cast<std::size_t>(above - bases.begin()) - 1;
}

GeopotentialLayers::GeopotentialLayers(std::vector<LayerBase> bases, double constant_K_m)
    : bases_(std::move(bases)), constant_K_m_(constant_K_m) {}

GeopotentialLayers GeopotentialLayers::chained(std::vector<LayerBase> bases, double constant_K_m) {
  for (std::size_t i = 1; i < bases.size(); ++i) {
    bases[i].pressure_Pa =
        geopotential_pressure(bases[i - 1], bases[i].altitude_m - bases[i - 1].altitude_m, constant_K_m);
  }
  return GeopotentialLayers(std::move(bases), constant_K_m);
}

TemperaturePressure GeopotentialLayers::at(double geopotential_altitude_m) const {
  const LayerBase& b = bases_[layer_index(bases_, geopotential_altitude_m)];
  const double dH = geopotential_altitude_m - b.altitude_m;
  return {b.temperature_K + b.lapse_K_m * dH, geopotential_pressure(b, dH, constant_K_m_)};  // Eq. IV-7, IV-8
}

GeometricLayers::GeometricLayers(std::vector<LayerBase> bases, double radius_m, double constant_K_m)
    : bases_(std::move(bases)), radius_m_(radius_m), constant_K_m_(constant_K_m) {
  for (std::size_t i = 1; i < bases_.size(); ++i) {
    bases_[i].pressure_Pa = pressure_in_layer(bases_[i - 1], bases_[i].altitude_m);
  }
}

// ln(p/p_B) = -k r^2 * integral from z_B to z of dz' / ((r + z')^2 T(z')), T = T_B + L (z' - z_B).
// With u = r + z and c = T_B - L u_B the integrand is 1/(u^2 (L u + c)), whose integral is
//   (L/c^2) ln(T u_B / (T_B u)) + (u - u_B)/(c u u_B),
// written with log1p so that thin slices keep their digits; L = 0 gives (u - u_B)/(T_B u u_B),
// the isothermal form of Eq. IV-11 region 3.
double GeometricLayers::pressure_in_layer(const LayerBase& b, double altitude_m) const {
  const double dz = altitude_m - b.altitude_m;
  const double u_base = radius_m_ + b.altitude_m;
  const double u = radius_m_ + altitude_m;
  double integral = 0.0;
  if (b.lapse_K_m == 0.0) {
    integral = dz / (b.temperature_K * u * u_base);
  } else {
    const double c = b.temperature_K - b.lapse_K_m * u_base;
    const double log_ratio = std::log1p(b.lapse_K_m * dz / b.temperature_K) - std::log1p(dz / u_base);
    integral = b.lapse_K_m / (c * c) * log_ratio + dz / (c * u * u_base);
  }
  return b.pressure_Pa * std::exp(-constant_K_m_ * radius_m_ * radius_m_ * integral);
}

TemperaturePressure GeometricLayers::at(double geometric_altitude_m) const {
  const LayerBase& b = bases_[layer_index(bases_, geometric_altitude_m)];
  return {b.temperature_K + b.lapse_K_m * (geometric_altitude_m - b.altitude_m),
          pressure_in_layer(b, geometric_altitude_m)};
}

}  // namespace openpost::atmosphere
