// Aerodynamic force cost (Eqs. V-14 to V-21): one aerodynamic_forces call with one 1-D table per
// coefficient (C_D in MACH, C_L in ALPHA, C_Y in BETA, 20 breakpoints each, linear), for both
// coefficient forms, at 1024 pseudo-random flight conditions cycled through. The three argument
// values are written into the VariableValues first, as the equations of motion would.

#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "openpost/vehicle/aerodynamics.hpp"

namespace {

using namespace openpost;
using namespace openpost::vehicle;

constexpr std::size_t point_count = 1024;  // a power of two: the index wraps with a mask
constexpr std::size_t breakpoint_count = 20;

constexpr VariableId kAlpha = variable_id("ALPHA");
constexpr VariableId kBeta = variable_id("BETA");
constexpr VariableId kMach = variable_id("MACH");

math::TableSpec table(const char* name, const char* argument, double lo, double hi) {
  math::TableSpec spec;
  spec.name = name;
  spec.argument_names = {argument};
  std::vector<double> x;
  for (std::size_t i = 0; i < breakpoint_count; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(breakpoint_count - 1);
    x.push_back(lo + (hi - lo) * t);
    spec.values.push_back(0.1 + 0.05 * std::sin(3.0 * t));
  }
  spec.breakpoints = {x};
  return spec;
}

struct Condition {
  double alpha_rad, beta_rad, mach, q_Pa;
};

void run(benchmark::State& state, AeroForm form) {
  AerodynamicsSettings settings;
  settings.form = form;
  settings.reference_area_m2 = 10.0;
  settings.drag_or_axial = {table("C1", "MACH", 0.0, 10.0)};
  settings.lift_or_normal = {table("C2", "ALPHA", -0.5, 1.5)};
  settings.side = {table("C3", "BETA", -0.3, 0.3)};
  Diagnostics diags;
  const AerodynamicsModel model = make_aerodynamics(settings, diags).value();

  std::mt19937_64 generator(20240601);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Condition> points(point_count);
  for (Condition& c : points)
    c = {-0.5 + 2.0 * unit(generator), -0.3 + 0.6 * unit(generator), 10.0 * unit(generator), 5.0e4 * unit(generator)};

  VariableValues values;
  std::size_t i = 0;
  for ([[maybe_unused]] auto _ : state) {
    const Condition& c = points[i];
    values[kAlpha] = c.alpha_rad;
    values[kBeta] = c.beta_rad;
    values[kMach] = c.mach;
    benchmark::DoNotOptimize(aerodynamic_forces(model, values, c.q_Pa, c.alpha_rad));
    i = (i + 1) & (point_count - 1);
  }
}

void AerodynamicForces_LiftDrag_1D(benchmark::State& state) { run(state, AeroForm::lift_drag); }
void AerodynamicForces_AxialNormal_1D(benchmark::State& state) { run(state, AeroForm::axial_normal); }

BENCHMARK(AerodynamicForces_LiftDrag_1D);
BENCHMARK(AerodynamicForces_AxialNormal_1D);

}  // namespace
