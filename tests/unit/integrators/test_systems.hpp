#pragma once
// Systems with known solutions for the integrator tests, and a fixed-step driver.

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>

#include "openpost/integrators/step_result.hpp"
#include "openpost/integrators/stepper.hpp"
#include "openpost/integrators/system.hpp"

namespace openpost::integrators::test {

// y' = y: y(t) = y(0) e^t.
inline DerivativeStatus exponential(double, std::span<const double> x, std::span<double> dxdt) {
  dxdt[0] = x[0];
  return DerivativeStatus::ok;
}

// The harmonic oscillator q'' = -q as x = (q, p): x(t) = (cos t, -sin t) from (1, 0).
inline DerivativeStatus oscillator(double, std::span<const double> x, std::span<double> dxdt) {
  dxdt[0] = x[1];
  dxdt[1] = -x[0];
  return DerivativeStatus::ok;
}

// Two-body motion, x = (r, v) in three dimensions, gravitational parameter mu.
struct TwoBody {
  double mu = 1.0;

  DerivativeStatus operator()(double, std::span<const double> x, std::span<double> dxdt) const {
    const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    const double k = -mu / (r2 * std::sqrt(r2));
    for (std::size_t i = 0; i < 3; ++i) {
      dxdt[i] = x[i + 3];
      dxdt[i + 3] = k * x[i];
    }
    return DerivativeStatus::ok;
  }
};

// The state at periapsis of the orbit with semimajor axis a and eccentricity e, its plane tilted
// by `inclination` about the x axis (the periapsis direction): r = a (1 - e),
// v = sqrt(mu (1 + e) / (a (1 - e))) (vis-viva at periapsis).
inline std::array<double, 6> periapsis_state(double mu, double a, double e, double inclination) {
  const double rp = a * (1.0 - e);
  const double vp = std::sqrt(mu * (1.0 + e) / rp);
  return {rp, 0.0, 0.0, 0.0, vp * std::cos(inclination), vp * std::sin(inclination)};
}

// The state at apoapsis of the same orbit, half a period later: r = a (1 + e) on the -x axis,
// v = sqrt(mu (1 - e) / (a (1 + e))) against the periapsis velocity's direction.
inline std::array<double, 6> apoapsis_state(double mu, double a, double e, double inclination) {
  const double ra = a * (1.0 + e);
  const double va = std::sqrt(mu * (1.0 - e) / ra);
  return {-ra, 0.0, 0.0, 0.0, -va * std::cos(inclination), -va * std::sin(inclination)};
}

inline double period(double mu, double a) { return 2.0 * std::numbers::pi * std::sqrt(a * a * a / mu); }

inline double specific_energy(double mu, std::span<const double> x) {
  const double v2 = x[3] * x[3] + x[4] * x[4] + x[5] * x[5];
  return 0.5 * v2 - mu / std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
}

inline std::array<double, 3> angular_momentum(std::span<const double> x) {
  return {x[1] * x[5] - x[2] * x[4], x[2] * x[3] - x[0] * x[5], x[0] * x[4] - x[1] * x[3]};
}

// Largest |a_i - b_i|.
inline double max_abs_diff(std::span<const double> a, std::span<const double> b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::fmax(d, std::fabs(a[i] - b[i]));
  return d;
}

// Takes `steps` steps of dt from t0; false at the first step that fails.
template <FixedStepper Stepper, System F>
bool integrate(Stepper& stepper, F& f, double t0, std::span<double> x, double dt, int steps) {
  double t = t0;
  for (int i = 0; i < steps; ++i) {
    if (!stepper.step(f, t, x, dt).ok()) return false;
    t += dt;
  }
  return true;
}

}  // namespace openpost::integrators::test
