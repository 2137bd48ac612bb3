#pragma once
// Dense output over one step, for locating events inside it (STYLE.md P5): the cubic Hermite
// interpolant through the step's end points and their derivatives (Hairer, Norsett & Wanner,
// "Solving Ordinary Differential Equations I", 2nd ed., section II.6). With theta = (t - t0) / h,
//   x(theta) = h00 x0 + h01 x1 + h (h10 f0 + h11 f1),
//   h00 = (1 + 2 theta)(1 - theta)^2, h01 = theta^2 (3 - 2 theta),
//   h10 = theta (1 - theta)^2,        h11 = -theta^2 (1 - theta).
// It needs no evaluation beyond those of the step. Its interpolation error is
// h^4/384 max|x''''| at most, so O(h^4) at any fixed theta (a dense output of order 3 in
// Hairer's counting, whose local error is O(h^{q+1})), on top of the method's own error at the
// ends; it returns x0 and x1 exactly at theta = 0 and 1.
//
// A view: it refers to the stepper's storage and is valid until that stepper's next step() or
// reset().

#include <cstddef>
#include <span>

namespace openpost::integrators {

class HermiteInterpolant {
 public:
  // x0, f0: state and derivative at t0; x1, f1: at t0 + h. All four of one size.
  HermiteInterpolant(double t0, double h, std::span<const double> x0, std::span<const double> f0,
                     std::span<const double> x1, std::span<const double> f1);

  [[nodiscard]] double t_begin() const { return t0_; }
  [[nodiscard]] double t_end() const { return t0_ + h_; }
  [[nodiscard]] std::size_t dimension() const { return x0_.size(); }

  // The interpolated state at t, meant for t in the step (beyond it, the cubic extrapolates).
  // Throws std::invalid_argument if x.size() != dimension().
  void state_at(double t, std::span<double> x) const;

 private:
  double t0_;
  double h_;
  std::span<const double> x0_;
  std::span<const double> f0_;
  std::span<const double> x1_;
  std::span<const double> f1_;
};

}  // namespace openpost::integrators
