#pragma once
// What one step reports. On anything but ok the stepper leaves the state as it was at the start
// of the step, so the caller can retry a shorter step (recoverable) or report the last good state
// (fatal).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "openpost/core/diagnostic.hpp"
#include "openpost/integrators/system.hpp"
#include "openpost/math/same_bits.hpp"

namespace openpost::integrators {

enum class StepFailure {
  none,
  derivative,        // the system returned recoverable or fatal at one evaluation
  state_not_finite,  // the new state holds a NaN or an infinity (always fatal)
};

struct StepResult {
  DerivativeStatus status = DerivativeStatus::ok;
  StepFailure failure = StepFailure::none;
  std::size_t stage = 0;      // derivative: 1-based stage; stages + 1 is the end-point evaluation
  double t_stage = 0.0;       // derivative: the time of that evaluation
  std::size_t component = 0;  // state_not_finite: index of the first non-finite component
  double value = 0.0;         // state_not_finite: its value

  [[nodiscard]] bool ok() const { return status == DerivativeStatus::ok; }
};

// The diagnostic for a failed step of `method` (with `stages` stages) from t with step dt: one of
// the INTEGRATION_* messages of messages.hpp. Precondition: !result.ok().
[[nodiscard]] Diagnostic step_failure_diagnostic(const StepResult& result, std::string_view method,
                                                 std::size_t stages, double t, double dt);

// The index of the first NaN or infinite element of x, or x.size() if every element is finite.
[[nodiscard]] std::size_t first_non_finite(std::span<const double> x);

// The result of a step whose evaluation number `stage` (1-based; stages + 1 for the end point) at
// t_stage returned `status`.
[[nodiscard]] StepResult derivative_failure(DerivativeStatus status, std::size_t stage, double t_stage);

// The result of a step whose new state has `value` (NaN or infinite) in `component`.
[[nodiscard]] StepResult state_not_finite(std::size_t component, double value);

}  // namespace openpost::integrators
