// One environment evaluation as the equations of motion will make it at every stage (issue 3's
// target: under 150 ns): the geodetic height (exact, without the arctangent of the latitude),
// J2-J4 gravity, the 1976 standard atmosphere at that height, the geographic frame from the
// position, and a wind from North/East component tables of altitude turned to inertial axes with
// the air-relative velocity (Eqs. IV-17, IV-18). The angles (latitudes, longitudes) are output
// quantities, computed at print and event times (BM_PlanetPosition in planet_bench.cpp). Positions are 1024
// pseudo-random points from 0 to 120 km over the whole globe, cycled, as in planet_bench.cpp.

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include <benchmark/benchmark.h>

#include "openpost/atmosphere/factory.hpp"
#include "openpost/atmosphere/wind.hpp"
#include "openpost/math/frames.hpp"
#include "openpost/planet/geodetic.hpp"
#include "openpost/planet/gravity_field.hpp"
#include "openpost/planet/presets.hpp"

namespace {

using openpost::Vec3;
namespace planet = openpost::planet;
namespace atmosphere = openpost::atmosphere;
namespace math = openpost::math;

constexpr std::size_t kPoints = 1024;

std::array<Vec3, kPoints> positions_I() {
  const planet::Spheroid wgs84(planet::kWgs84);
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> sin_lat(-1.0, 1.0), lon(-std::numbers::pi, std::numbers::pi), h(0.0, 1.2e5);
  std::array<Vec3, kPoints> out;
  for (Vec3& r : out) r = planet::r_E_from_geodetic(wgs84, {std::asin(sin_lat(rng)), lon(rng), h(rng)});
  return out;
}

math::TableSpec wind_table(const char* name, double low_m_s, double high_m_s) {
  math::TableSpec t;
  t.name = name;
  t.argument_names = {"ALTITO"};
  t.breakpoints = {{0.0, 1e4, 2e4, 3e4, 5e4, 8e4, 1.2e5}};
  t.values = {low_m_s, 0.5 * (low_m_s + high_m_s), high_m_s, high_m_s, 0.5 * high_m_s, 0.0, 0.0};
  return t;
}

void BM_EnvironmentEvaluation(benchmark::State& state) {
  const planet::Spheroid shape(planet::kWgs84);
  const Vec3 omega_I(0.0, 0.0, planet::kWgs84.rotation_rate_rad_s);
  const planet::GravityField gravity = planet::make_gravity_field(planet::ZonalGravitySettings{4}, planet::kSmithsonian);
  const auto air = atmosphere::make_atmosphere(atmosphere::Us1976Settings{});
  atmosphere::WindComponentSettings wind_settings;
  wind_settings.north_m_s = wind_table("NORTH", 2.0, 15.0);
  wind_settings.east_m_s = wind_table("EAST", 5.0, 40.0);
  const atmosphere::Wind wind = atmosphere::make_wind(wind_settings);
  const auto points = positions_I();
  const Vec3 v_I(7000.0, 1000.0, 200.0);
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec3& r_I = points[i];
    const planet::GeodeticNormal normal = planet::geodetic_normal(shape, std::sqrt(r_I.x() * r_I.x() + r_I.y() * r_I.y()), r_I.z());
    const Vec3 g_I = planet::gravity_acceleration_I(gravity, r_I);
    const atmosphere::AtmosphereState state_air = air->evaluate(normal.height_m);
    const openpost::Mat3 C_GI = math::make_C_GI(r_I);
    const Vec3 v_rel_I = atmosphere::air_relative_velocity_I(
        v_I, r_I, omega_I, atmosphere::wind_I(wind.wind_G(normal.height_m), C_GI));
    benchmark::DoNotOptimize(g_I);
    benchmark::DoNotOptimize(state_air);
    benchmark::DoNotOptimize(v_rel_I);
    i = (i + 1) & (kPoints - 1);
  }
}
BENCHMARK(BM_EnvironmentEvaluation);

}  // namespace
