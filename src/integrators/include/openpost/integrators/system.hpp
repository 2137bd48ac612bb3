#pragma once
// The system an integrator advances: dx/dt = f(t, x) on a flat state (STYLE.md P3, P6).
//
// A system is anything callable as
//   DerivativeStatus f(double t, std::span<const double> x, std::span<double> dxdt)
// that writes dx/dt into `dxdt` (sized like `x`) and says whether it could (STYLE.md P4, after
// SUNDIALS' return convention):
//   ok           dxdt holds the derivative;
//   recoverable  not at this (t, x), but a shorter step may succeed (e.g. a table argument out of
//                range at a trial stage of a long step);
//   fatal        stop the run (a NaN, a bad configuration).
// The integrators call it several times per step at trial states, so it must be a pure function
// of (t, x) and the configuration it was built with.

#include <concepts>
#include <span>

namespace openpost::integrators {

enum class DerivativeStatus { ok, recoverable, fatal };

template <typename F>
concept System = requires(F& f, double t, std::span<const double> x, std::span<double> dxdt) {
  { f(t, x, dxdt) } -> std::same_as<DerivativeStatus>;
};

}  // namespace openpost::integrators
