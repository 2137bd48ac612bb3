#pragma once
// Laplace's method (manual Section VI, "Laplace's method", Eqs. VI-27 to VI-31): a fixed-step
// stepper (FixedStepper, stepper.hpp) for a nonthrusting vehicle in vacuum over a spherical
// planet. The position and velocity (three components each, at position_index and
// velocity_index of the state) are advanced exactly on the two-body conic by kepler_step
// (kepler_step.hpp); whatever the system says of their derivatives is not used (the system's
// other forces are ignored: for perturbations use Encke, encke.hpp). The other components
// (mass, integrals of the trajectory) are advanced by classical RK4 (Table VI-1), with the
// system evaluated at the stage times t, t + dt/2 (twice) and t + dt, at the exact two-body
// position and velocity of those times. With no other components the system is never called.
//
// As in ExplicitRungeKutta, the system is also evaluated at the end point (for the dense output)
// and that evaluation is the next step's first stage when the next step starts where this one
// ended: 4 evaluations a step in a run of steps. The dense output is the cubic Hermite
// interpolant with the two-body derivatives (v, -mu r / r^3) for the position and velocity.
// The workspace is allocated at construction; step() allocates nothing.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/linear_algebra.hpp"
#include "openpost/integrators/explicit_runge_kutta.hpp"
#include "openpost/integrators/hermite_interpolant.hpp"
#include "openpost/integrators/kepler_step.hpp"
#include "openpost/integrators/step_result.hpp"
#include "openpost/integrators/stepper.hpp"
#include "openpost/integrators/system.hpp"

namespace openpost::integrators {

namespace detail {
// Throws std::invalid_argument unless mu is positive and finite and the three-component blocks
// at position_index and velocity_index lie inside the state and do not overlap.
void check_kepler_layout(std::string_view method, std::size_t dimension, double mu,
                         std::size_t position_index, std::size_t velocity_index);
// The indices of the state outside the position and velocity blocks, in increasing order.
[[nodiscard]] std::vector<std::size_t> non_kinematic_indices(std::size_t dimension, std::size_t position_index,
                                                             std::size_t velocity_index);
}  // namespace detail

class Laplace {
 public:
  static constexpr std::string_view name = "LAPLACE";
  static constexpr int order = 4;     // of the other components; position and velocity are exact
  static constexpr std::size_t stages = 4;

  // Throws std::invalid_argument on a layout detail::check_kepler_layout rejects.
  Laplace(std::size_t dimension, double mu_m3_s2, std::size_t position_index = 0, std::size_t velocity_index = 3);

  [[nodiscard]] std::size_t dimension() const { return n_; }
  [[nodiscard]] double mu_m3_s2() const { return mu_; }
  // The system's calls so far (counts every call, failed or not).
  [[nodiscard]] std::size_t derivative_evaluations() const { return evaluations_; }

  // Advances x from t to t + dt (dt may be negative). On failure x is unchanged: a derivative
  // failure names the stage (5 is the end point); a state that is not finite at the start or
  // the end is state_not_finite. Throws std::invalid_argument if x.size() != dimension() or
  // the position is zero.
  StepResult step(System auto&& system, double t, std::span<double> x, double dt) {
    if (x.size() != n_) detail::throw_state_size_mismatch(name, n_, x.size());
    if (const std::size_t bad = first_non_finite(x); bad < n_) return state_not_finite(bad, x[bad]);
    const bool with_others = !others_.empty();
    const bool reuse = with_others && end_valid_ && t == t_end_ && math::same_bits(x, x1());
    dense_valid_ = false;
    const Vec3 r0 = read(x, ip_);
    const Vec3 v0 = read(x, iv_);
    const KeplerState half = kepler_step(r0, v0, mu_, 0.5 * dt);  // Eq. VI-27
    const KeplerState end = kepler_step(r0, v0, mu_, dt);
    if (with_others) {
      // Classical RK4 on the other components; the stage states carry the exact r, v.
      if (reuse) {
        std::ranges::copy(f1(), k(0).begin());
      } else if (const DerivativeStatus s = evaluate(system, t, x, k(0)); s != DerivativeStatus::ok) {
        return derivative_failure(s, 1, t);
      }
      const double t_half = t + 0.5 * dt;
      std::ranges::copy(x, y().begin());
      write(y(), half);
      constexpr std::array<double, 3> kFraction{0.5, 0.5, 1.0};
      for (std::size_t i = 1; i < 4; ++i) {
        if (i == 3) write(y(), end);
        for (const std::size_t m : others_) y()[m] = x[m] + kFraction[i - 1] * dt * k(i - 1)[m];
        const double t_i = i == 3 ? t + dt : t_half;
        if (const DerivativeStatus s = evaluate(system, t_i, y(), k(i)); s != DerivativeStatus::ok)
          return derivative_failure(s, i + 1, t_i);
      }
    }
    end_valid_ = false;  // x1 and f1 are about to be overwritten
    std::ranges::copy(x, x1().begin());
    write(x1(), end);
    for (const std::size_t m : others_)
      x1()[m] = x[m] + dt / 6.0 * (k(0)[m] + 2.0 * k(1)[m] + 2.0 * k(2)[m] + k(3)[m]);
    if (const std::size_t bad = first_non_finite(x1()); bad < n_) return state_not_finite(bad, x1()[bad]);
    const double t1 = t + dt;
    if (with_others) {
      if (const DerivativeStatus s = evaluate(system, t1, x1(), f1()); s != DerivativeStatus::ok)
        return derivative_failure(s, stages + 1, t1);
      std::ranges::copy(k(0), f0().begin());
    }
    set_two_body_rates(f0(), r0, v0);
    set_two_body_rates(f1(), end.r_m, end.v_m_s);
    std::ranges::copy(x, x0().begin());
    std::ranges::copy(x1(), x.begin());
    t0_ = t;
    h_ = dt;
    t_end_ = t1;
    end_valid_ = with_others;
    dense_valid_ = true;
    return StepResult{};
  }

  // The diagnostic for a failed step from t with step dt (see step_failure_diagnostic).
  [[nodiscard]] Diagnostic failure_diagnostic(const StepResult& result, double t, double dt) const;

  void reset() {
    end_valid_ = false;
    dense_valid_ = false;
  }

  // The cubic Hermite interpolant over the last step, if the last call of step() succeeded (and
  // no reset() came since); valid until the next step() or reset().
  [[nodiscard]] std::optional<HermiteInterpolant> dense_output() const;

 private:
  std::size_t n_;
  double mu_;
  std::size_t ip_;
  std::size_t iv_;
  std::vector<std::size_t> others_;
  std::vector<double> work_;  // k_1..k_4 | stage state y | x0 | x1 | f0 | f1
  std::size_t evaluations_ = 0;
  double t0_ = 0.0;
  double h_ = 0.0;
  double t_end_ = 0.0;
  bool end_valid_ = false;    // f1 is f(t_end_, x1) (its other components)
  bool dense_valid_ = false;  // the last step succeeded

  [[nodiscard]] std::span<const double> part(std::size_t p) const {
    return std::span<const double>(work_).subspan(p * n_, n_);
  }
  [[nodiscard]] std::span<double> part(std::size_t p) { return std::span<double>(work_).subspan(p * n_, n_); }
  [[nodiscard]] std::span<double> k(std::size_t i) { return part(i); }
  [[nodiscard]] std::span<double> y() { return part(4); }
  [[nodiscard]] std::span<double> x0() { return part(5); }
  [[nodiscard]] std::span<double> x1() { return part(6); }
  [[nodiscard]] std::span<double> f0() { return part(7); }
  [[nodiscard]] std::span<double> f1() { return part(8); }

  template <typename F>
  DerivativeStatus evaluate(F& system, double t, std::span<const double> x, std::span<double> dxdt) {
    ++evaluations_;
    return system(t, x, dxdt);
  }

  [[nodiscard]] static Vec3 read(std::span<const double> x, std::size_t i) { return Vec3(x[i], x[i + 1], x[i + 2]); }
  void write(std::span<double> x, const KeplerState& s) const {
    for (std::size_t j = 0; j < 3; ++j) {
      x[ip_ + j] = s.r_m(static_cast<Eigen::Index>(j));
      x[iv_ + j] = s.v_m_s(static_cast<Eigen::Index>(j));
    }
  }
  // The position and velocity rows of dx/dt on the conic: v and -mu r / r^3.
  void set_two_body_rates(std::span<double> dxdt, const Vec3& r, const Vec3& v) const;

};

static_assert(FixedStepper<Laplace>);

}  // namespace openpost::integrators
