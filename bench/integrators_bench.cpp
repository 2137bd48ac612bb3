// Cost of one fixed step on a 7-component state (position, velocity, mass) with a cheap two-body
// derivative (one square root, one division), ns per step. Two cases per method:
//   Continue: steps follow each other, so each reuses the last end-point derivative as its
//             first stage (s evaluations per step);
//   Restart:  reset() before every step (s + 1 evaluations), as after every event.
// Run from a Release build, e.g.
//   build/release/bench/openpost_bench_integrators --benchmark_repetitions=5
// (the programs below already ask for 5 repetitions and report mean, median and spread).

#include <array>
#include <cmath>
#include <cstddef>
#include <span>

#include <benchmark/benchmark.h>

#include "openpost/integrators/rk4.hpp"
#include "openpost/integrators/shanks8.hpp"

namespace {

namespace integ = openpost::integrators;

constexpr double kMu = 3.986004418e14;  // m^3/s^2
constexpr double kMassFlow = -2.5;      // kg/s, a constant mass rate (the mass is not used)

// A function object, as the equations of motion will be (a distinct type, so the call inlines).
struct TwoBody {
  integ::DerivativeStatus operator()(double, std::span<const double> x, std::span<double> dxdt) const {
    const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    const double k = -kMu / (r2 * std::sqrt(r2));
    for (std::size_t i = 0; i < 3; ++i) {
      dxdt[i] = x[i + 3];
      dxdt[i + 3] = k * x[i];
    }
    dxdt[6] = kMassFlow;
    return integ::DerivativeStatus::ok;
  }
};

// A 300 km circular orbit, 1000 kg.
constexpr std::array<double, 7> kStart{6678137.0, 0.0, 0.0, 0.0, 7725.84, 0.0, 1000.0};

template <typename Stepper, bool kRestart>
void BM_Step(benchmark::State& state) {
  Stepper stepper(kStart.size());
  std::array<double, 7> x = kStart;
  const double dt = 1.0;
  double t = 0.0;
  for (auto _ : state) {
    if constexpr (kRestart) stepper.reset();
    const integ::StepResult r = stepper.step(TwoBody{}, t, x, dt);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(x.data());
    t += dt;
  }
  state.counters["evaluations/step"] =
      static_cast<double>(Stepper::stages) + (kRestart ? 1.0 : 0.0);
}

BENCHMARK_TEMPLATE(BM_Step, integ::Rk4, false)->Name("Rk4_Continue")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_TEMPLATE(BM_Step, integ::Rk4, true)->Name("Rk4_Restart")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_TEMPLATE(BM_Step, integ::Shanks8, false)->Name("Shanks8_Continue")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_TEMPLATE(BM_Step, integ::Shanks8, true)->Name("Shanks8_Restart")->Repetitions(5)->ReportAggregatesOnly(true);

// One derivative evaluation alone, for scale.
void BM_TwoBodyDerivative(benchmark::State& state) {
  std::array<double, 7> dxdt{};
  std::array<double, 7> x = kStart;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x.data());
    benchmark::DoNotOptimize(TwoBody{}(0.0, x, dxdt));
    benchmark::DoNotOptimize(dxdt.data());
  }
}
BENCHMARK(BM_TwoBodyDerivative)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
