#include "openpost/integrators/adams.hpp"

#include "adams_cvode.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "openpost/integrators/explicit_runge_kutta.hpp"
#include "openpost/integrators/messages.hpp"

namespace openpost::integrators {

Adams::Adams(std::size_t dimension, const AdamsTolerances& tolerances)
    : n_(dimension), tolerances_(tolerances), work_(4 * dimension) {
  if (dimension == 0) throw std::invalid_argument("ADAMS stepper: the state dimension is 0");
  if (!(tolerances.relative >= 0.0) || !(tolerances.absolute >= 0.0) ||
      (tolerances.relative == 0.0 && tolerances.absolute == 0.0))
    throw std::invalid_argument(fmt::format(
        "ADAMS stepper: the tolerances must be >= 0 and not both 0 (relative {}, absolute {})",
        tolerances.relative, tolerances.absolute));
  if (tolerances.max_order < 1 || tolerances.max_order > 12)
    throw std::invalid_argument(fmt::format(
        "ADAMS stepper: the maximum order must be 1 to 12 (given {})", tolerances.max_order));
  if (!(tolerances.max_step_s >= 0.0))
    throw std::invalid_argument(fmt::format(
        "ADAMS stepper: the maximum step must be >= 0 (0: none), given {}", tolerances.max_step_s));
  cvode_ = std::make_unique<Cvode>(dimension);
}

Adams::Adams(const Adams& other)
    : n_(other.n_),
      tolerances_(other.tolerances_),
      work_(other.work_),
      t0_(other.t0_),
      h_(other.h_),
      t_end_(other.t_end_),
      end_valid_(false),  // no history: the copy's next step reinitializes
      forward_(other.forward_),
      dense_valid_(other.dense_valid_),
      evaluations_base_(other.derivative_evaluations()),
      steps_base_(other.internal_steps()),
      event_evaluations_base_(other.event_evaluations()),
      restarts_(other.restarts_),
      failure_(other.failure_),
      cvode_(std::make_unique<Cvode>(other.n_)) {}

Adams& Adams::operator=(const Adams& other) {
  if (this != &other) {
    Adams copy(other);
    *this = std::move(copy);
  }
  return *this;
}

Adams::Adams(Adams&& other) noexcept = default;
Adams& Adams::operator=(Adams&& other) noexcept = default;
Adams::~Adams() = default;

void Adams::reset() {
  end_valid_ = false;
  dense_valid_ = false;
}

std::size_t Adams::derivative_evaluations() const {
  return evaluations_base_ + (cvode_ ? cvode_->evaluations() : 0);
}

std::size_t Adams::event_evaluations() const {
  return event_evaluations_base_ + (cvode_ ? cvode_->event_evaluations() : 0);
}

std::size_t Adams::internal_steps() const { return steps_base_ + (cvode_ ? cvode_->steps() : 0); }

std::optional<HermiteInterpolant> Adams::dense_output() const {
  if (!dense_valid_) return std::nullopt;
  return HermiteInterpolant(t0_, h_, part(0), part(1), part(2), part(3));
}

StepResult Adams::step_erased(detail::AdamsRhs rhs, void* system, double t, std::span<double> x,
                              double dt) {
  return advance(rhs, system, nullptr, nullptr, {}, t, x, dt, nullptr);
}

StepResult Adams::step_to_root_erased(detail::AdamsRhs rhs, void* system,
                                      detail::AdamsEvents events, void* event_object,
                                      std::span<const int> directions, double t,
                                      std::span<double> x, double dt, AdamsRoot& root) {
  for (std::size_t i = 0; i < directions.size(); ++i)
    if (directions[i] < -1 || directions[i] > 1)
      throw std::invalid_argument(fmt::format(
          "ADAMS stepper: the direction of event function [{}] must be -1, 0 or +1 (given {})", i,
          directions[i]));
  if (directions.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::invalid_argument("ADAMS stepper: too many event functions");
  return advance(rhs, system, directions.empty() ? nullptr : events, event_object, directions, t, x,
                 dt, &root);
}

namespace {
void adams_no_root(AdamsRoot* root, double t_end, std::size_t functions) {
  if (root == nullptr) return;
  root->found = false;
  root->t = t_end;
  root->which.assign(functions, 0);
}
}  // namespace

StepResult Adams::advance(detail::AdamsRhs rhs, void* system, detail::AdamsEvents events,
                          void* event_object, std::span<const int> directions, double t,
                          std::span<double> x, double dt, AdamsRoot* root) {
  if (x.size() != n_) detail::throw_state_size_mismatch(name, n_, x.size());
  dense_valid_ = false;
  if (dt == 0.0) {  // nothing to do; the history, if any, stays usable
    adams_no_root(root, t, directions.size());
    return StepResult{};
  }
  Cvode& c = *cvode_;
  void* m = c.memory.get();
  const std::size_t n_events = events != nullptr ? directions.size() : 0;
  // With events, CVODE's root search continues only where it has been on with these functions
  // since the last (re)initialization (see the header: "Continuation with events").
  const bool roots_ok = n_events == 0 || (c.roots_continuous && c.n_events == n_events);
  const bool resume = end_valid_ && roots_ok && t == t_end_ && (dt > 0.0) == forward_ &&
                      math::same_bits(x, part(2));
  end_valid_ = false;
  const double t1 = t + dt;
  // CVODE cannot start a step this short (CV_TOO_CLOSE); one Euler step is exact to rounding.
  if (!resume && std::fabs(dt) < 4.0 * std::numeric_limits<double>::epsilon() *
                                      std::fmax(std::fabs(t), std::fabs(t1))) {
    StepResult r = euler_step(rhs, system, t, x, dt);
    if (r.ok()) adams_no_root(root, t1, directions.size());
    return r;
  }
  const std::span<double> y(N_VGetArrayPointer(c.y.get()), n_);
  std::ranges::copy(x, y.begin());
  c.begin_call(rhs, system, events, event_object);
  if (resume) {
    std::ranges::copy(part(3), part(1).begin());  // f0 = the last call's f1
    c.capture_f0 = nullptr;
  } else {
    if (!c.initialized) {
      c.init(t, tolerances_);
    } else {
      evaluations_base_ += c.evaluations();
      steps_base_ += c.steps();
      event_evaluations_base_ += c.event_evaluations();
      detail::adams_check(CVodeReInit(m, t, c.y.get()), "CVodeReInit");
    }
    c.roots_continuous = false;
    c.capture_f0 = part(1).data();
    ++restarts_;
  }
  if (n_events > 0) {
    if (!c.roots_continuous) {
      // CVodeReInit keeps the root functions but not their state: CVODE's gactive (a function
      // exactly 0 at the start is switched off until it moves) survives ReInit and CVodeRootInit
      // with an unchanged count. Dropping and re-creating them resets it (and the directions).
      detail::adams_check(CVodeRootInit(m, 0, nullptr), "CVodeRootInit");
      detail::adams_check(CVodeRootInit(m, static_cast<int>(n_events), &Cvode::root_callback),
                  "CVodeRootInit");
      c.n_events = n_events;
      c.roots_continuous = true;
      c.root_info.assign(n_events, 0);
    }
    c.directions.assign(directions.begin(), directions.end());
    detail::adams_check(CVodeSetRootDirection(m, c.directions.data()), "CVodeSetRootDirection");
  } else if (c.n_events > 0) {
    detail::adams_check(CVodeRootInit(m, 0, nullptr), "CVodeRootInit");  // step(): roots off
    c.n_events = 0;
    c.roots_continuous = false;
  }
  std::ranges::copy(x, part(0).begin());
  // After a root CVODE's own time may lie beyond t (its last internal step went past the root);
  // a call ending before it is CVODE's interpolation, and CVodeSetStopTime refuses a stop time
  // it has passed. A stop time well beyond CVODE's time then keeps CVODE's stop tests out of the
  // way (the previous one may still be set, at CVODE's time, and would return there).
  sunrealtype t_cvode = t;
  if (resume) detail::adams_check(CVodeGetCurrentTime(m, &t_cvode), "CVodeGetCurrentTime");
  if ((t1 - t_cvode) * dt < 0.0) {
    sunrealtype h_last = 0.0;
    sunrealtype h_next = 0.0;
    detail::adams_check(CVodeGetLastStep(m, &h_last), "CVodeGetLastStep");
    detail::adams_check(CVodeGetCurrentStep(m, &h_next), "CVodeGetCurrentStep");
    const double reach =
        std::fabs(t_cvode - t) + 1e5 * std::fmax(std::fabs(h_last), std::fabs(h_next));
    detail::adams_check(CVodeSetStopTime(m, t_cvode + std::copysign(reach, dt)), "CVodeSetStopTime");
  } else {
    detail::adams_check(CVodeSetStopTime(m, t1), "CVodeSetStopTime");
  }
  sunrealtype t_reached = t;
  const int flag = CVode(m, t1, c.y.get(), &t_reached, CV_NORMAL);
  c.end_call();
  if (c.exception) std::rethrow_exception(std::exchange(c.exception, nullptr));
  if (flag < 0) {
    // A failed evaluation explains the failure, whatever CVODE made of it (see rhs_callback).
    if (c.event_failed)
      return fail(c.event_not_finite ? FailureKind::event_not_finite : FailureKind::event,
                  DerivativeStatus::fatal, flag, c.eval_t);
    if (c.fatal)
      return fail(c.not_finite ? FailureKind::derivative_not_finite : FailureKind::derivative,
                  DerivativeStatus::fatal, flag, c.eval_t);
    if (c.recoverable_failures > 0)
      return fail(FailureKind::derivative, DerivativeStatus::recoverable, flag, c.eval_t);
    sunrealtype t_cur = t;
    CVodeGetCurrentTime(m, &t_cur);
    switch (flag) {
      case CV_TOO_MUCH_WORK:
      case CV_ERR_FAILURE:
      case CV_CONV_FAILURE:
        return fail(FailureKind::solver, DerivativeStatus::recoverable, flag, t_cur);
      default:
        return fail(FailureKind::solver, DerivativeStatus::fatal, flag, t_cur);
    }
  }
  const bool at_root = flag == CV_ROOT_RETURN;
  const double t_stop = at_root ? t_reached : t1;
  if (const std::size_t bad = first_non_finite(y); bad < n_) {
    StepResult r = fail(FailureKind::state_not_finite, DerivativeStatus::fatal, flag, t_stop);
    r.component = failure_.component = bad;
    r.value = failure_.value = y[bad];
    return r;
  }
  if (!at_root && t_reached != t1)
    throw std::logic_error(fmt::format("ADAMS stepper: CVODE returned at t = {} ({}), not at the "
                                       "end of the call t = {}",
                                       t_reached, detail::adams_flag_name(flag), t1));
  detail::adams_check(CVodeGetDky(m, t_reached, 1, c.dky.get()), "CVodeGetDky");
  const std::span<const double> dky(N_VGetArrayPointer(c.dky.get()), n_);
  std::ranges::copy(dky, part(3).begin());
  std::ranges::copy(y, part(2).begin());
  std::ranges::copy(y, x.begin());
  if (root != nullptr) {
    if (at_root) {
      detail::adams_check(CVodeGetRootInfo(m, c.root_info.data()), "CVodeGetRootInfo");
      root->found = true;
      root->t = t_reached;
      root->which.assign(c.root_info.begin(), c.root_info.end());
    } else {
      adams_no_root(root, t1, directions.size());
    }
  }
  t0_ = t;
  h_ = t_stop - t;
  t_end_ = t_stop;
  forward_ = dt > 0.0;
  end_valid_ = true;
  dense_valid_ = h_ != 0.0;  // a root at the start (CVODE's close-root check) has no interval
  return StepResult{};
}

StepResult Adams::euler_step(detail::AdamsRhs rhs, void* system, double t, std::span<double> x,
                             double dt) {
  ++evaluations_base_;
  const DerivativeStatus s = rhs(system, t, std::span<const double>(x), part(1));
  Cvode& c = *cvode_;
  c.message.clear();
  if (s != DerivativeStatus::ok) return fail(FailureKind::derivative, s, CV_SUCCESS, t);
  if (const std::size_t bad = first_non_finite(part(1)); bad < n_) {
    c.eval_component = bad;
    c.eval_value = part(1)[bad];
    return fail(FailureKind::derivative_not_finite, DerivativeStatus::fatal, CV_SUCCESS, t);
  }
  std::ranges::copy(x, part(0).begin());
  for (std::size_t i = 0; i < n_; ++i) part(2)[i] = x[i] + dt * part(1)[i];
  if (const std::size_t bad = first_non_finite(part(2)); bad < n_) {
    StepResult r = fail(FailureKind::state_not_finite, DerivativeStatus::fatal, CV_SUCCESS, t + dt);
    r.component = failure_.component = bad;
    r.value = failure_.value = part(2)[bad];
    return r;
  }
  std::ranges::copy(part(1), part(3).begin());  // f1 = f0: the step is a few roundings long
  std::ranges::copy(part(2), x.begin());
  t0_ = t;
  h_ = dt;
  dense_valid_ = true;  // end_valid_ stays false: the next step reinitializes CVODE
  return StepResult{};
}

StepResult Adams::fail(FailureKind kind, DerivativeStatus status, int flag, double t_fail) {
  const Cvode& c = *cvode_;
  failure_.kind = kind;
  failure_.flag = flag;
  failure_.t = t_fail;
  failure_.component = c.eval_component;
  failure_.value = c.eval_value;
  failure_.cvode_message = c.message;
  StepResult r;
  r.status = status;
  switch (kind) {
    case FailureKind::derivative:
      r.failure = StepFailure::derivative;
      break;
    case FailureKind::derivative_not_finite:
      r.failure = StepFailure::derivative;
      r.component = c.eval_component;
      r.value = c.eval_value;
      break;
    case FailureKind::state_not_finite:
      r.failure = StepFailure::state_not_finite;
      break;
    case FailureKind::event_not_finite:
      r.component = c.eval_component;
      r.value = c.eval_value;
      r.failure = StepFailure::none;  // no StepFailure names the event functions
      break;
    case FailureKind::event:
    case FailureKind::none:
    case FailureKind::solver:
      r.failure = StepFailure::none;  // CVODE's own failure: no StepFailure names it
      break;
  }
  r.t_stage = t_fail;
  return r;
}

Diagnostic Adams::failure_diagnostic(const StepResult& result, double t, double dt) const {
  const std::string flag = detail::adams_flag_name(failure_.flag);
  switch (failure_.kind) {
    case FailureKind::derivative:
      return make_diagnostic(
          result.status == DerivativeStatus::recoverable ? messages::derivative_recoverable
                                                         : messages::derivative_fatal,
          name,
          failure_.flag == CV_SUCCESS
              ? std::string("the start point (a step too short for CVODE: one Euler step)")
              : fmt::format("a trial point of an internal step (CVODE gave up: {})", flag),
          failure_.t, t, dt);
    case FailureKind::derivative_not_finite:
      return make_diagnostic(messages::adams_derivative_not_finite, failure_.t, failure_.component,
                             failure_.value, t, dt);
    case FailureKind::state_not_finite:
      return make_diagnostic(messages::state_not_finite, name, t, dt, failure_.component,
                             failure_.value);
    case FailureKind::event:
      return make_diagnostic(messages::adams_event_failed, failure_.t, t, dt);
    case FailureKind::event_not_finite:
      return make_diagnostic(messages::adams_event_not_finite, failure_.t, failure_.component,
                             failure_.value, t, dt);
    case FailureKind::none:
    case FailureKind::solver:
      break;
  }
  Diagnostic d = make_diagnostic(
      messages::adams_failed, t, dt, failure_.t, flag,
      failure_.cvode_message.empty() ? std::string("no message") : failure_.cvode_message);
  switch (failure_.flag) {
    case CV_TOO_MUCH_WORK:
      d.suggestion = fmt::format(
          "CVODE took its limit of {} internal steps in this call: the problem may be stiff; "
          "loosen the tolerances or shorten the step",
          max_internal_steps);
      break;
    case CV_TOO_MUCH_ACC:
      d.suggestion = "the tolerances ask for more than double precision gives here: loosen them";
      break;
    case CV_ERR_FAILURE:
    case CV_CONV_FAILURE:
      d.suggestion =
          "the internal step collapsed: the derivative may be discontinuous or singular here; a "
          "shorter step restarts the method";
      break;
    default:
      break;
  }
  return d;
}

}  // namespace openpost::integrators
