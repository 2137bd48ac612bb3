#pragma once
// Detecting and locating, inside one integration step, the time at which an event's criterion
// reaches its target (manual p. VI-3 and VI-4, the time-to-go logic, Eq. VI-1). With
// g(t) = value(criterion)(t) - target, and g0, g1 its values at the step's start and end:
//
// * crosses(g0, g1, tol, direction) says whether the event occurs in the step;
// * met_at_start(g, tol) says whether an event occurs the moment it starts being monitored;
// * locate_crossing(g, t0, g0, t1, g1, settings) finds the time (docs/events.md, section 3).

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <stdexcept>

#include "openpost/events/event_spec.hpp"

namespace openpost::events {

// The sign test alone: g changes sign the way `direction` allows. A zero at the step's end
// belongs to this step (increasing: g0 < 0 <= g1), a zero at its start to the step before.
[[nodiscard]] constexpr bool brackets(double g0, double g1, CrossingDirection direction) {
  const bool up = g0 < 0.0 && g1 >= 0.0;
  const bool down = g0 > 0.0 && g1 <= 0.0;
  switch (direction) {
    case CrossingDirection::increasing: return up;
    case CrossingDirection::decreasing: return down;
    case CrossingDirection::either: break;
  }
  return up || down;
}

// The detection test (POST: "bracketed", or "within the specified tolerance of the desired
// value"): g brackets zero, or the step ends within tolerance of it, coming from the side the
// direction allows. A criterion that touches its target without crossing is seen only if a
// step ends within tolerance of it.
[[nodiscard]] constexpr bool crosses(double g0, double g1, double tolerance, CrossingDirection direction) {
  if (brackets(g0, g1, direction)) return true;
  if (!(g1 <= tolerance && g1 >= -tolerance)) return false;
  switch (direction) {
    case CrossingDirection::increasing: return g0 < 0.0;
    case CrossingDirection::decreasing: return g0 > 0.0;
    case CrossingDirection::either: break;
  }
  return true;
}

// An event whose criterion is already within tolerance of its target when it starts being
// monitored (at t0, or when the event before it occurs) occurs at once, whatever its direction:
// "the event criterion for a given event specifies the conditions at the beginning of the
// corresponding phase" (p. VI-2), so a phase may have zero length (e.g. TDURP = 0).
[[nodiscard]] constexpr bool met_at_start(double g, double tolerance) {
  return g <= tolerance && g >= -tolerance;
}

struct LocateSettings {
  double criterion_tolerance = 0.0;  // CRTOL: done when |g| <= this
  // Done when the bracket is narrower than this times max(1 s, |t0|, |t1|) (about 4500 ulps of
  // t: well above rounding, well below any step).
  double relative_time_tolerance = 1e-12;
  // POST stops after 20 time-to-go iterations (p. VI-4). The safeguard may spend bisections on
  // a criterion that is not smooth: log2(10 s / 1e-11 s) = 40 halvings of a 10 s step.
  std::size_t max_evaluations = 50;
};

enum class LocateStatus {
  criterion_met,         // |g(t)| <= criterion tolerance
  time_converged,        // the bracket is below the time tolerance (t is its end past the crossing)
  too_many_evaluations,  // t is the best time found
  not_finite,            // g(t) is a NaN or infinite
};

struct LocateResult {
  LocateStatus status = LocateStatus::criterion_met;
  double t = 0.0;
  double g = 0.0;
  std::size_t evaluations = 0;  // calls of g; the ends' values are the caller's

  [[nodiscard]] bool ok() const {
    return status == LocateStatus::criterion_met || status == LocateStatus::time_converged;
  }
};

// Finds t in [t0, t1] (either order) where g crosses zero, given g0 = g(t0) and g1 = g(t1) for
// which crosses() holds. Evaluates g(t) for t strictly inside, as few times as it can: each call
// may re-integrate from the step start. An end within tolerance is returned at once (t0 first,
// the earlier time the criterion is met). Otherwise the first trial time is POST's time-to-go,
// Eq. VI-1, dt* = -y(t) dt / (y(t + dt) - y(t)) (the secant through the ends), and the next ones
// come from Chandrupatla's method (T. R. Chandrupatla, "A new hybrid quadratic/bisection
// algorithm for finding the zero of a nonlinear function without using derivatives", Advances
// in Engineering Software 28 (1997) 145-149): inverse quadratic interpolation through the last
// three points where it is safe, bisection where it is not, so that the bracket always shrinks.
// docs/events.md compares it with Brent's method. A function that cannot be evaluated returns a
// NaN. A g without a sign change or an end within tolerance is a caller's bug
// (std::invalid_argument).
template <typename G>
  requires std::invocable<G&, double> && std::convertible_to<std::invoke_result_t<G&, double>, double>
[[nodiscard]] LocateResult locate_crossing(G&& g, double t0, double g0, double t1, double g1,
                                           const LocateSettings& settings) {
  const double ftol = settings.criterion_tolerance;
  if (met_at_start(g0, ftol)) return {LocateStatus::criterion_met, t0, g0, 0};
  if (met_at_start(g1, ftol)) return {LocateStatus::criterion_met, t1, g1, 0};
  if (!((g0 < 0.0 && g1 > 0.0) || (g0 > 0.0 && g1 < 0.0)))
    throw std::invalid_argument("locate_crossing: g does not change sign over [t0, t1]");

  constexpr double eps = std::numeric_limits<double>::epsilon();
  const double xtol = settings.relative_time_tolerance * std::max({1.0, std::abs(t0), std::abs(t1)});
  // [a, b] brackets the root, a the latest point; c is the point before, on a's side.
  double a = t0, fa = g0, b = t1, fb = g1, c = t0, fc = g0;
  double fraction = g0 / (g0 - g1);  // of the way from a to b: Eq. VI-1
  std::size_t evaluations = 0;
  for (;;) {
    const bool a_best = std::abs(fa) < std::abs(fb);
    const double t_best = a_best ? a : b, g_best = a_best ? fa : fb;
    const double half_tol = 2.0 * eps * std::max(std::abs(a), std::abs(b)) + 0.5 * xtol;
    if (std::abs(b - a) <= 2.0 * half_tol) {
      const bool a_past = (fa > 0.0) == (g1 > 0.0);  // report the end past the crossing
      return {LocateStatus::time_converged, a_past ? a : b, a_past ? fa : fb, evaluations};
    }
    if (evaluations == settings.max_evaluations)
      return {LocateStatus::too_many_evaluations, t_best, g_best, evaluations};
    // A trial within half the time tolerance of an end teaches nothing: keep away from them.
    const double limit = half_tol / std::abs(b - a);
    const double t = a + std::clamp(fraction, limit, 1.0 - limit) * (b - a);
    const double ft = static_cast<double>(g(t));
    ++evaluations;
    if (!std::isfinite(ft)) return {LocateStatus::not_finite, t, ft, evaluations};
    if (std::abs(ft) <= ftol) return {LocateStatus::criterion_met, t, ft, evaluations};
    if ((ft > 0.0) == (fa > 0.0)) {
      c = a;
      fc = fa;
    } else {
      c = b;
      fc = fb;
      b = a;
      fb = fa;
    }
    a = t;
    fa = ft;
    // Inverse quadratic interpolation through (a, b, c) where Chandrupatla's test on xi and phi
    // shows it is safe, else bisection.
    const double xi = (a - b) / (c - b), phi = (fa - fb) / (fc - fb);
    fraction = (phi * phi < xi && (1.0 - phi) * (1.0 - phi) < 1.0 - xi)
                   ? fa / (fb - fa) * fc / (fb - fc) + (c - a) / (b - a) * fa / (fc - fa) * fb / (fc - fb)
                   : 0.5;
  }
}

}  // namespace openpost::events
