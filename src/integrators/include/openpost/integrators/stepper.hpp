#pragma once
// The fixed-step stepper concept (STYLE.md P6, after odeint's Stepper and CVODE's small call
// surface). A stepper is built once for a state dimension (its workspace is allocated then, so a
// step allocates nothing) and offers:
//   step(system, t, x, dt) -> StepResult  advance x (in place) from t to t + dt, or leave it
//                                         unchanged and say why not;
//   reset()                               forget everything carried from earlier steps: call it
//                                         at a phase start, whenever the system changes;
//   dense_output()                        the interpolant over the last step, if it succeeded;
//   order, name, dimension().
// Variable-step multistep methods (Adams) will satisfy a wider concept; reset() is where they
// rebuild their history.

#include <concepts>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "openpost/integrators/hermite_interpolant.hpp"
#include "openpost/integrators/step_result.hpp"
#include "openpost/integrators/system.hpp"

namespace openpost::integrators {

namespace detail {
// A system with nothing but the required signature, to state the stepper concept.
struct SystemArchetype {
  DerivativeStatus operator()(double t, std::span<const double> x, std::span<double> dxdt) const;
};
}  // namespace detail

template <typename S>
concept FixedStepper = requires(S& s, const S& cs, detail::SystemArchetype& f, double t,
                                std::span<double> x, double dt) {
  { s.step(f, t, x, dt) } -> std::same_as<StepResult>;
  s.reset();
  { cs.dense_output() } -> std::same_as<std::optional<HermiteInterpolant>>;
  { cs.dimension() } -> std::same_as<std::size_t>;
  { S::order } -> std::convertible_to<int>;
  { S::name } -> std::convertible_to<std::string_view>;
};

}  // namespace openpost::integrators
