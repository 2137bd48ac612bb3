// Atmosphere and wind cost: one 1976 standard evaluation (altitudes spread over 0-120 km, so the
// layers, the 80-86 km M/M0 table and the thermosphere table all take part), and one wind
// evaluation (speed/azimuth tables of 20 rows, Eq. IV-16, then IV-17 and IV-18 to the
// atmosphere-relative velocity in ECI), each at 1024 pseudo-random points cycled through.

#include <cstddef>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "openpost/atmosphere/factory.hpp"
#include "openpost/atmosphere/wind.hpp"
#include "openpost/math/frames.hpp"

namespace {

using namespace openpost;
using namespace openpost::atmosphere;

constexpr std::size_t point_count = 1024;  // a power of two: the index wraps with a mask

std::vector<double> uniform_points(double lo, double hi) {
  std::mt19937_64 generator(20240601);
  std::uniform_real_distribution<double> uniform(lo, hi);
  std::vector<double> points(point_count);
  for (double& x : points) x = uniform(generator);
  return points;
}

void Us1976_evaluate(benchmark::State& state) {
  const auto atmosphere = make_atmosphere(Us1976Settings{});
  const std::vector<double> altitudes = uniform_points(0.0, 120e3);
  std::size_t i = 0;
  for ([[maybe_unused]] auto _ : state) {
    benchmark::DoNotOptimize(atmosphere->evaluate(altitudes[i]));
    i = (i + 1) & (point_count - 1);
  }
}

math::TableSpec altitude_table(const char* name, double v0, double dv) {
  math::TableSpec spec;
  spec.name = name;
  spec.argument_names = {"ALTITO"};
  spec.breakpoints.emplace_back();
  for (int k = 0; k < 20; ++k) {
    spec.breakpoints[0].push_back(1000.0 * k);
    spec.values.push_back(v0 + dv * k);
  }
  return spec;
}

void Wind_air_relative_velocity(benchmark::State& state) {
  WindSpeedAzimuthSettings settings;
  settings.speed_m_s = altitude_table("VW", 2.0, 1.5);
  settings.azimuth_rad = altitude_table("AZW", 4.0, 0.02);
  const Wind wind = make_wind(settings);
  const std::vector<double> altitudes = uniform_points(0.0, 19e3);
  const Mat3 C_GI = math::make_C_GI(0.5, 1.0);
  const Vec3 omega_I(0.0, 0.0, 7.292115e-5);
  const Vec3 r_I = C_GI.transpose() * Vec3(0.0, 0.0, -6.4e6);
  const Vec3 v_I(100.0, 7000.0, 200.0);
  std::size_t i = 0;
  for ([[maybe_unused]] auto _ : state) {
    benchmark::DoNotOptimize(air_relative_velocity_I(v_I, r_I, omega_I, wind_I(wind.wind_G(altitudes[i]), C_GI)));
    i = (i + 1) & (point_count - 1);
  }
}

BENCHMARK(Us1976_evaluate);
BENCHMARK(Wind_air_relative_velocity);

}  // namespace
