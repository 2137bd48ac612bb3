#pragma once
// Shared helpers of the orbit tests: angle comparisons, a conic state built in the perifocal frame
// (independent of state_from_orbit's Eq. VI-13), and quadrature of Kepler's second law.

#include <cmath>
#include <functional>
#include <numbers>

#include "openpost/core/linear_algebra.hpp"

namespace openpost::orbit::test {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = kPi / 180.0;
inline constexpr double kEarthMu_m3_s2 = 398600.4418e9;  // the mu of Vallado's Example 2-5

// |a - b| reduced to [0, pi]: the distance between two angles on the circle.
inline double angle_distance(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * kPi));
}

// Angle between two vectors, by atan2 (accurate for small angles).
inline double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

struct State {
  Vec3 r;
  Vec3 v;
};

// The point at true anomaly theta of the conic (p, e) whose perigee is along C.col(0) and whose
// angular momentum is along C.col(2) (C a rotation): r = p/(1 + e cos theta) (cos, sin, 0),
// V = sqrt(mu/p) (-sin theta, e + cos theta, 0) in the perifocal frame.
inline State perifocal_state(double p, double e, double theta, double mu, const Mat3& C) {
  const double r = p / (1.0 + e * std::cos(theta));
  const double k = std::sqrt(mu / p);
  return {C * Vec3(r * std::cos(theta), r * std::sin(theta), 0.0),
          C * Vec3(-k * std::sin(theta), k * (e + std::cos(theta)), 0.0)};
}

// A rotation that puts the perifocal frame in a general attitude (no axis near a frame axis).
inline Mat3 general_attitude() {
  return (Eigen::AngleAxisd(0.7, Vec3::UnitZ()) * Eigen::AngleAxisd(1.1, Vec3::UnitX()) *
          Eigen::AngleAxisd(-0.4, Vec3::UnitZ()))
      .toRotationMatrix();
}

// 5-point Gauss-Legendre rule on [a, b] (exact for polynomials of degree 9).
inline double gauss_legendre5(const std::function<double(double)>& f, double a, double b) {
  const double x1 = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double x2 = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double w0 = 128.0 / 225.0;
  const double w1 = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0;
  const double w2 = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  return h *
         (w0 * f(c) + w1 * (f(c - h * x1) + f(c + h * x1)) + w2 * (f(c - h * x2) + f(c + h * x2)));
}

// Adaptive bisection with the 5-point rule: an interval is accepted when its two halves agree
// with it to `tol` (halved at each level), or to rounding (1e-14 relative).
inline double integrate_adaptive(const std::function<double(double)>& f, double a, double b,
                                 double whole, double tol, int depth) {
  const double m = 0.5 * (a + b);
  const double left = gauss_legendre5(f, a, m), right = gauss_legendre5(f, m, b);
  const double delta = std::abs(left + right - whole);
  if (depth <= 0 || delta <= tol || delta <= 1e-14 * std::abs(left + right)) return left + right;
  return integrate_adaptive(f, a, m, left, 0.5 * tol, depth - 1) +
         integrate_adaptive(f, m, b, right, 0.5 * tol, depth - 1);
}

// The integral of f over [a, b] to about `rel_tol` of its size.
inline double integrate(const std::function<double(double)>& f, double a, double b,
                        double rel_tol) {
  const double first = gauss_legendre5(f, a, b);
  return integrate_adaptive(f, a, b, first, rel_tol * std::abs(first), 30);
}

// Time from perigee to true anomaly theta (signed) by Kepler's second law, dt = r^2 / h dtheta.
inline double time_from_perigee_by_quadrature(double p, double e, double theta, double mu) {
  const double h = std::sqrt(mu * p);
  const auto dt = [&](double t) {
    const double r = p / (1.0 + e * std::cos(t));
    return r * r / h;
  };
  return integrate(dt, 0.0, theta, 1e-14);
}

}  // namespace openpost::orbit::test
