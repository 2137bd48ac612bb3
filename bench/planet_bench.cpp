// Planet model cost per call: the auxiliary position quantities from r_I (geodetic latitude and
// height by Vermeille's closed form, plus geocentric latitude, longitudes and Eq. IV-1's radius),
// the exact geodetic conversion alone, and J2-J4 gravity (Eqs. IV-3, IV-4) through the variant
// dispatch, at 1024 pseudo-random positions between -10 km and 1000 km over the whole globe,
// cycled through so that the branch predictor sees a realistic spread.

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>

#include <benchmark/benchmark.h>

#include "openpost/planet/geodetic.hpp"
#include "openpost/planet/gravity_field.hpp"
#include "openpost/planet/planet_position.hpp"
#include "openpost/planet/presets.hpp"

namespace {

using openpost::Vec3;
namespace planet = openpost::planet;

constexpr std::size_t point_count = 1024;  // a power of two: the index wraps with a mask

std::array<Vec3, point_count> positions_I() {
  const planet::Spheroid wgs84(planet::kWgs84);
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> sin_lat(-1.0, 1.0);
  std::uniform_real_distribution<double> lon(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> height(-1e4, 1e6);
  std::array<Vec3, point_count> out;
  for (Vec3& r_I : out)
    r_I = planet::r_E_from_geodetic(wgs84, {std::asin(sin_lat(rng)), lon(rng), height(rng)});
  return out;
}

void BM_PlanetPosition(benchmark::State& state) {
  const planet::Spheroid wgs84(planet::kWgs84);
  const auto points = positions_I();
  std::size_t i = 0;
  for (auto _ : state) {
    const planet::PlanetPosition p =
        planet::planet_position(wgs84, planet::kWgs84.rotation_rate_rad_s, points[i], 12.5);
    benchmark::DoNotOptimize(p);
    i = (i + 1) & (point_count - 1);
  }
}
BENCHMARK(BM_PlanetPosition);

void BM_GeodeticFromCartesian(benchmark::State& state) {
  const planet::Spheroid wgs84(planet::kWgs84);
  const auto points = positions_I();
  std::size_t i = 0;
  for (auto _ : state) {
    const planet::GeodeticPosition g = planet::geodetic_from_r_E(wgs84, points[i]);
    benchmark::DoNotOptimize(g);
    i = (i + 1) & (point_count - 1);
  }
}
BENCHMARK(BM_GeodeticFromCartesian);

void BM_GravityJ4(benchmark::State& state) {
  const planet::GravityField field = planet::make_gravity_field(
      planet::ZonalGravitySettings{.max_degree = 4}, planet::kSmithsonian);
  const auto points = positions_I();
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec3 g_I = planet::gravity_acceleration_I(field, points[i]);
    benchmark::DoNotOptimize(g_I);
    i = (i + 1) & (point_count - 1);
  }
}
BENCHMARK(BM_GravityJ4);

void BM_GravityPointMass(benchmark::State& state) {
  const planet::GravityField field =
      planet::make_gravity_field(planet::PointMassGravitySettings{}, planet::kSphere);
  const auto points = positions_I();
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec3 g_I = planet::gravity_acceleration_I(field, points[i]);
    benchmark::DoNotOptimize(g_I);
    i = (i + 1) & (point_count - 1);
  }
}
BENCHMARK(BM_GravityPointMass);

}  // namespace
