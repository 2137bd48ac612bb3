#pragma once
// Layered hydrostatic atmospheres (the building block of the standard and Patrick AFB atmospheres): the temperature is linear
// in altitude within each layer and the pressure follows from the hydrostatic equation
// dp/p = -(g M0 / R*) dz / T with M constant. Two kinds of altitude:
//   GeopotentialLayers: T linear in geopotential H, constant g0 (Eq. IV-7, IV-8).
//   GeometricLayers:    T linear in geometric z, inverse-square gravity g = g_s (r/(r + z))^2
//                       (the 1962 standard above 90 km; Patrick AFB 1963, Eq. IV-11, IV-12).
// Each layer runs from its base to the next base; the last one continues upwards, the first one
// downwards. Evaluation allocates nothing.

#include <cstddef>
#include <span>
#include <vector>

#include "openpost/atmosphere/gas.hpp"

namespace openpost::atmosphere {

struct LayerBase {
  double altitude_m = 0.0;     // H_B (geopotential) or h_B (geometric)
  double temperature_K = 0.0;  // T_MB
  double lapse_K_m = 0.0;      // L_MB: dT/dH or dT/dz up to the next base
  double pressure_Pa = 0.0;    // P_B
};

struct TemperaturePressure {
  double temperature_K;
  double pressure_Pa;
};

// Index of the layer holding `altitude` (bases sorted increasing; the first layer below its base).
[[nodiscard]] std::size_t layer_index(std::span<const LayerBase> bases, double altitude);

class GeopotentialLayers {
 public:
  // Bases as given, base pressures included (POST's Table IV-1). `constant_K_m` is g0/R, the
  // hydrostatic constant of Eq. IV-8 (g0 M0 / R* for the standards' SI constants).
  explicit GeopotentialLayers(std::vector<LayerBase> bases, double constant_K_m = kHydrostaticConstant_K_m);
  // Bases with the pressure of the first given; the others follow by Eq. IV-8, so that the
  // profile is continuous (the standards define their base pressures this way).
  [[nodiscard]] static GeopotentialLayers chained(std::vector<LayerBase> bases,
                                                  double constant_K_m = kHydrostaticConstant_K_m);

  [[nodiscard]] TemperaturePressure at(double geopotential_altitude_m) const;
  [[nodiscard]] std::span<const LayerBase> bases() const { return bases_; }

 private:
  std::vector<LayerBase> bases_;
  double constant_K_m_;
};

class GeometricLayers {
 public:
  // `radius_m` is r of g = g_s (r/(r+z))^2 and `constant_K_m` is g_s M0 r^2 / R* divided by r^2,
  // i.e. g_s M0 / R* (K/m). The first base's pressure is given; the others are chained.
  GeometricLayers(std::vector<LayerBase> bases, double radius_m, double constant_K_m);

  [[nodiscard]] TemperaturePressure at(double geometric_altitude_m) const;
  [[nodiscard]] std::span<const LayerBase> bases() const { return bases_; }

 private:
  [[nodiscard]] double pressure_in_layer(const LayerBase& base, double altitude_m) const;

  std::vector<LayerBase> bases_;
  double radius_m_;
  double constant_K_m_;
};

}  // namespace openpost::atmosphere
