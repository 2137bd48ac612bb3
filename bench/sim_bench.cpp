// The simulation engine on NESC check-case 6 (a 1-slug sphere, CD = 0.1, dropped from 30 000 ft
// over the rotating WGS-84 Earth with J2 and the 1976 atmosphere): issue 5's targets are under
// 300 ns for one derivative evaluation and under 0.5 ms of CPU for the whole 30 s run with RK4 at
// DT = 0.1 s, output writing excluded.
//   BM_Case6Derivative  one evaluate_derivative, on states spread along the case's trajectory
//   BM_Case6Run         fly(deck) from the parsed deck: set-up, 300 RK4 steps, event, no output

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <memory>

#include "openpost/atmosphere/factory.hpp"
#include "openpost/core/diagnostic.hpp"
#include "openpost/core/units.hpp"
#include "openpost/dynamics/equations_of_motion.hpp"
#include "openpost/dynamics/state_layout.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/planet/presets.hpp"
#include "openpost/sim/flight.hpp"
#include "openpost/vehicle/aerodynamics.hpp"

namespace {

using namespace openpost;

constexpr const char* kCase6Deck = R"($GENDAT
  UNITS = 'ENGLISH', PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'US1976',
  GDLAT = 0.0, LONG = 0.0, ALTITO = 30000.0, VELR = 0.0,
  WGTSG = 32.174049, SREF = 0.1963495, AERO = 'LIFTDRAG', CDT = 'CD_SPHERE',
  INTEG = 'RK4', DT = 0.1, FESN = 100,
$END
$GENDAT  EVENT = 100, CRITR = 'TIME', VALUE = 30.0  $END
$TABLE   NAME = 'CD_SPHERE', ARGS = 'MACH', X = 0.0, 10.0, F = 0.1, 0.1  $END
)";

dynamics::FlightModel case6_model() {
  math::TableSpec cd;
  cd.name = "CD_SPHERE";
  cd.argument_names = {"MACH"};
  cd.breakpoints = {{0.0, 10.0}};
  cd.values = {0.1, 0.1};
  vehicle::AerodynamicsSettings aero;
  aero.form = vehicle::AeroForm::lift_drag;
  aero.reference_area_m2 = 0.1963495 * kFoot_m * kFoot_m;
  aero.drag_or_axial = {cd};
  Diagnostics out;
  return dynamics::FlightModel{
      .planet = planet::kWgs84,
      .spheroid = planet::Spheroid(planet::kWgs84),
      .gravity = planet::make_gravity_field(*planet::gravity_settings_named("J2"), planet::kWgs84),
      .atmosphere = atmosphere::make_atmosphere(atmosphere::Us1976Settings{}),
      .wind = atmosphere::Wind(),
      .wind_argument = variable_id("ALTITO"),
      .aerodynamics = *vehicle::make_aerodynamics(aero, out),
      .attitude = {},
      .hold_down = dynamics::HoldDown::none,
      .integrands = {},
      .derivative_needs_auxiliary = false,
      .phase_start_time_s = 0.0,
      .initial_position_E_m = Vec3::Zero(),
  };
}

void BM_Case6Derivative(benchmark::State& state) {
  const dynamics::FlightModel model = case6_model();
  // 64 states along the drop: 30 000 ft down to 16 000 ft, falling at up to 860 ft/s, carried
  // east by the Earth's rotation.
  constexpr std::size_t kStates = 64;
  std::array<std::array<double, 7>, kStates> states{};
  for (std::size_t i = 0; i < kStates; ++i) {
    const double f = static_cast<double>(i) / kStates;
    const double r = 6378137.0 + (30000.0 - 14000.0 * f) * kFoot_m;
    states[i] = {r, 13.97 * f, 0.0, -262.0 * f, 7.292115e-5 * r, 0.0, 14.593902937206};
  }
  std::array<double, 7> dxdt{};
  VariableValues values;
  std::size_t i = 0;
  for (auto _ : state) {
    dynamics::evaluate_derivative(model, 0.0, states[i], dxdt, values);
    benchmark::DoNotOptimize(dxdt.data());
    i = (i + 1) % kStates;
  }
}
BENCHMARK(BM_Case6Derivative);

void BM_Case6Run(benchmark::State& state) {
  Diagnostics out;
  const input::Deck deck = *input::read_deck_text(kCase6Deck, "case6.deck", out);
  for (auto _ : state) {
    const sim::FlightResult result = sim::fly(deck, nullptr);
    benchmark::DoNotOptimize(result.steps);
    if (result.end != sim::FlightEnd::final_event) state.SkipWithError("case 6 did not reach its final event");
  }
}
BENCHMARK(BM_Case6Run)->Unit(benchmark::kMicrosecond);

}  // namespace
