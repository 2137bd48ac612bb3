// Layered hydrostatics: the closed-form pressure of a layer with T linear in geometric altitude
// and inverse-square gravity, against a direct quadrature of the hydrostatic equation, and the
// chained base pressures of the 1976 layers against the published ones.

#include "openpost/atmosphere/hydrostatics.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

#include "openpost/atmosphere/gas.hpp"

namespace openpost::atmosphere {
namespace {

// ln(p/p_B) = -k r^2 * integral dz / ((r + z)^2 T(z)) by composite Simpson with n intervals.
double quadrature_pressure(const LayerBase& b, double z, double radius, double k, std::size_t n) {
  const double h = (z - b.altitude_m) / static_cast<double>(n);
  const auto f = [&](double x) {
    const double t = b.temperature_K + b.lapse_K_m * (x - b.altitude_m);
    return 1.0 / ((radius + x) * (radius + x) * t);
  };
  double sum = f(b.altitude_m) + f(z);
  for (std::size_t i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * f(b.altitude_m + h * static_cast<double>(i));
  return b.pressure_Pa * std::exp(-k * radius * radius * sum * h / 3.0);
}

TEST(GeometricLayers, ClosedFormMatchesQuadratureOfTheHydrostaticEquation) {
  // Gradients of the 1962 thermosphere (+3 K/km from 90 km) and a cooling layer (-2.8 K/km).
  // Simpson with 20000 intervals is accurate to ~1e-14 here; 1e-11 leaves room for rounding.
  for (const LayerBase base : {LayerBase{90000.0, 180.65, 3.0e-3, 0.164374}, LayerBase{51000.0, 270.65, -2.8e-3, 66.9}}) {
    const GeometricLayers layers({base}, kStandardEarthRadius_m, kHydrostaticConstant_K_m);
    for (const double dz : {1.0, 500.0, 10000.0, 20000.0}) {
      const double z = base.altitude_m + dz;
      const double expected = quadrature_pressure(base, z, kStandardEarthRadius_m, kHydrostaticConstant_K_m, 20000);
      EXPECT_NEAR(layers.at(z).pressure_Pa / expected - 1.0, 0.0, 1e-11) << "dz = " << dz;
      EXPECT_DOUBLE_EQ(layers.at(z).temperature_K, base.temperature_K + base.lapse_K_m * dz);
    }
  }
}

TEST(GeometricLayers, IsothermalFormIsTheLimitOfAVanishingGradient) {
  // The two branches of the closed form must agree as L -> 0: L = 1e-12 K/m over 7 km changes T
  // by 7e-9 K, p by ~1e-12; a cancellation in the gradient branch would show far above 1e-9.
  const GeometricLayers isothermal({{83004.0, 180.65, 0.0, 0.5}}, 6344860.0, 0.0341);
  const GeometricLayers nearly({{83004.0, 180.65, 1e-12, 0.5}}, 6344860.0, 0.0341);
  EXPECT_NEAR(nearly.at(90000.0).pressure_Pa / isothermal.at(90000.0).pressure_Pa - 1.0, 0.0, 1e-9);
}

TEST(GeopotentialLayers, ChainedBasePressuresEqualThe1976StandardsPublishedOnes) {
  // numerical_data.md 3.2 (P_b, 7 significant figures: rounding <= 2.2e-7 relative).
  const std::vector<double> published{101325.0, 22632.06, 5474.889, 868.0187, 110.9063, 66.93887, 3.956420, 0.3733836};
  const GeopotentialLayers layers = GeopotentialLayers::chained({{0.0, 288.15, -6.5e-3, 101325.0},
                                                                 {11000.0, 216.65, 0.0, 0.0},
                                                                 {20000.0, 216.65, 1.0e-3, 0.0},
                                                                 {32000.0, 228.65, 2.8e-3, 0.0},
                                                                 {47000.0, 270.65, 0.0, 0.0},
                                                                 {51000.0, 270.65, -2.8e-3, 0.0},
                                                                 {71000.0, 214.65, -2.0e-3, 0.0},
                                                                 {84852.0, 186.946, 0.0, 0.0}});
  for (std::size_t i = 0; i < published.size(); ++i) {
    EXPECT_NEAR(layers.bases()[i].pressure_Pa / published[i] - 1.0, 0.0, 5e-7) << "base " << i;
  }
}

TEST(LayerIndex, PicksTheLayerWhoseBaseIsAtOrBelowAndExtendsTheEnds) {
  const std::vector<LayerBase> bases{{0.0, 1.0, 0.0, 1.0}, {10.0, 1.0, 0.0, 1.0}, {20.0, 1.0, 0.0, 1.0}};
  EXPECT_EQ(layer_index(bases, -5.0), 0U);
  EXPECT_EQ(layer_index(bases, 9.99), 0U);
  EXPECT_EQ(layer_index(bases, 10.0), 1U);
  EXPECT_EQ(layer_index(bases, 25.0), 2U);
}

}  // namespace
}  // namespace openpost::atmosphere
