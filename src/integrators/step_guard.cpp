#include "openpost/integrators/step_guard.hpp"

#include "openpost/integrators/messages.hpp"

namespace openpost::integrators {

std::optional<Diagnostic> StepGuard::count_step(double t) {
  if (count_ >= max_steps_) {
    Diagnostic d = make_diagnostic(messages::too_many_steps, max_steps_, t);
    d.suggestion =
        "the step size may be far too small for the interval, or an awaited event never occurs";
    return d;
  }
  ++count_;
  return std::nullopt;
}

}  // namespace openpost::integrators
