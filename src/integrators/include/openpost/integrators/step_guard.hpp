#pragma once
// A step-count guard for propagation loops (odeint's max_step_checker, CVODE's mxstep and
// CV_TOO_MUCH_WORK): a loop whose step is far too small for its interval, or that waits for an
// event that never comes, stops with a message naming the time and the count instead of
// running on.
//
//   StepGuard guard(max_steps);
//   while (t < t_end) {
//     if (auto d = guard.count_step(t)) return fail(std::move(*d));
//     ... step ...
//   }

#include <cstdint>
#include <optional>

#include "openpost/core/diagnostic.hpp"

namespace openpost::integrators {

class StepGuard {
 public:
  explicit StepGuard(std::uint64_t max_steps) : max_steps_(max_steps) {}

  // Call before each step, from time t. Counts the step, or, when max_steps steps have already
  // been taken, returns INTEGRATION_TOO_MANY_STEPS naming t and the limit. Allocates only then.
  [[nodiscard]] std::optional<Diagnostic> count_step(double t);

  // Starts the count again (a new phase or interval).
  void reset() { count_ = 0; }

  [[nodiscard]] std::uint64_t count() const { return count_; }
  [[nodiscard]] std::uint64_t max_steps() const { return max_steps_; }

 private:
  std::uint64_t max_steps_;
  std::uint64_t count_ = 0;
};

}  // namespace openpost::integrators
