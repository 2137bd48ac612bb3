#pragma once
// Encke's method (manual Section VI, "Encke's method", Eqs. VI-32 to VI-34), rectified at every
// step as in POST, over an explicit Runge-Kutta method (Method as for ExplicitRungeKutta:
// Rk4Method, Shanks8Method). A fixed-step stepper (FixedStepper, stepper.hpp).
//
// From the state (r0, v0) at the step's start, the Keplerian reference r_k(t'), v_k(t') is the
// two-body motion from (r0, v0) by Laplace's equations (kepler_step, VI-33). The total motion is
//   r = r_k + dr,  v = v_k + dv                                                      (VI-32)
// and the deviation, zero at the start, obeys (VI-34, written with r = r_k + dr)
//   d(dr)/dt = dv,  d(dv)/dt = a_total(r, v) - (-mu r_k / |r_k|^3),
// where a_total, the system's velocity rows of dx/dt at the full state, holds the two-body term
// at r and every perturbation: the difference is the perturbations plus the gravitational
// increment g(r_k + dr) - g(r_k) of VI-34. The Runge-Kutta method integrates (dr, dv) and the
// other components of the state (mass, ...) over the step; at each stage the system is evaluated
// at the full state (r_k(t_s) + dr_s, v_k(t_s) + dv_s, others_s). At the end
// x = (r_k(t + dt) + dr, v_k(t + dt) + dv, others), and the next step starts a new reference
// (rectification). The deviation's derivative is small (J2: 1e-3 of the two-body term), so the
// method's truncation error shrinks by that ratio against Cowell's (integrating a_total).
//
// Cancellation. a_total and the two-body term are subtracted in double: the difference carries
// an absolute error of about 1e-16 |g|, i.e. a relative error of 1e-16 / (|a_pert| / |g|),
// harmless for perturbation ratios above about 1e-13. Like the manual, this does not use the
// Q-series for g(r_k + dr) - g(r_k): the system's total acceleration is not split.
//
// As in ExplicitRungeKutta, the end-point derivative (for the dense output) is the next step's
// first stage when the next step starts where this one ended: s evaluations a step in a run of
// steps, plus one kepler_step per distinct stage time. The dense output is the cubic Hermite
// interpolant of the total state. The workspace is allocated at construction; step() allocates
// nothing.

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
#include "openpost/integrators/butcher_tableau.hpp"
#include "openpost/integrators/explicit_runge_kutta.hpp"
#include "openpost/integrators/hermite_interpolant.hpp"
#include "openpost/integrators/kepler_step.hpp"
#include "openpost/integrators/laplace.hpp"
#include "openpost/integrators/rk4.hpp"
#include "openpost/integrators/step_result.hpp"
#include "openpost/integrators/stepper.hpp"
#include "openpost/integrators/system.hpp"

namespace openpost::integrators {

namespace detail {
// "ENCKE (" + Method::name + ")", e.g. "ENCKE (RK4)".
template <typename Method>
inline constexpr auto encke_name_chars = [] {
  constexpr std::string_view prefix = "ENCKE (";
  std::array<char, prefix.size() + Method::name.size() + 1> out{};
  std::size_t i = 0;
  for (const char c : prefix) out[i++] = c;
  for (const char c : Method::name) out[i++] = c;
  out[i] = ')';
  return out;
}();
}  // namespace detail

template <typename Method>
class Encke {
  static_assert(is_consistent(Method::tableau),
                "the Butcher array must be explicit, its rows must sum to c and its weights to 1");
  static constexpr std::size_t kStages = Method::tableau.c.size();
  static constexpr TableauValues<kStages> kCoef{Method::tableau};

 public:
  static constexpr std::string_view name{detail::encke_name_chars<Method>.data(),
                                         detail::encke_name_chars<Method>.size()};
  static constexpr int order = Method::order;
  static constexpr std::size_t stages = kStages;

  // Throws std::invalid_argument on a layout detail::check_kepler_layout rejects.
  Encke(std::size_t dimension, double mu_m3_s2, std::size_t position_index = 0, std::size_t velocity_index = 3)
      : n_(dimension), mu_(mu_m3_s2), ip_(position_index), iv_(velocity_index) {
    detail::check_kepler_layout(name, dimension, mu_m3_s2, position_index, velocity_index);
    work_.assign((kStages + 7) * dimension, 0.0);
  }

  [[nodiscard]] std::size_t dimension() const { return n_; }
  [[nodiscard]] double mu_m3_s2() const { return mu_; }
  // The system's calls so far (counts every call, failed or not).
  [[nodiscard]] std::size_t derivative_evaluations() const { return evaluations_; }

  // Advances x from t to t + dt (dt may be negative). On failure x is unchanged and the result
  // says which evaluation failed (stages + 1 is the end point) or which component is not finite.
  // Throws std::invalid_argument if x.size() != dimension() or the position is zero.
  StepResult step(System auto&& system, double t, std::span<double> x, double dt) {
    if (x.size() != n_) detail::throw_state_size_mismatch(name, n_, x.size());
    if (const std::size_t bad = first_non_finite(x); bad < n_) return state_not_finite(bad, x[bad]);
    const bool reuse = end_valid_ && t == t_end_ && math::same_bits(x, x1());
    dense_valid_ = false;
    r_ref_[0] = read(x, ip_);
    v_ref_[0] = read(x, iv_);
    // The deviation state at the start: dr = dv = 0, the other components as they are.
    std::ranges::copy(x, z0().begin());
    for (std::size_t j = 0; j < 3; ++j) z0()[ip_ + j] = z0()[iv_ + j] = 0.0;
    // Stage 1: the full state is x itself (c_1 = 0).
    if (reuse) {
      std::ranges::copy(f1(), f0().begin());
    } else if (const DerivativeStatus s = evaluate(system, t, x, f0()); s != DerivativeStatus::ok) {
      return derivative_failure(s, 1, t);
    }
    std::ranges::copy(f0(), k(0).begin());
    to_deviation_rates(k(0), z0(), r_ref_[0]);
    for (std::size_t i = 1; i < kStages; ++i) {
      // The reference at t + c_i dt (Eq. VI-33), once per distinct c_i.
      if (kCoef.c[i] == kCoef.c[i - 1]) {
        r_ref_[i] = r_ref_[i - 1];
        v_ref_[i] = v_ref_[i - 1];
      } else {
        const KeplerState ref = kepler_step(r_ref_[0], v_ref_[0], mu_, kCoef.c[i] * dt);
        r_ref_[i] = ref.r_m;
        v_ref_[i] = ref.v_m_s;
      }
      combine(kCoef.a[i], i, dt, z());
      std::ranges::copy(z(), y().begin());
      add_reference(y(), r_ref_[i], v_ref_[i]);
      const double t_i = t + kCoef.c[i] * dt;
      if (const DerivativeStatus s = evaluate(system, t_i, y(), k(i)); s != DerivativeStatus::ok)
        return derivative_failure(s, i + 1, t_i);
      to_deviation_rates(k(i), z(), r_ref_[i]);
    }
    // The reference at the end.
    Vec3 r_end = r_ref_[kStages - 1];
    Vec3 v_end = v_ref_[kStages - 1];
    if (kCoef.c[kStages - 1] != 1.0) {
      const KeplerState ref = kepler_step(r_ref_[0], v_ref_[0], mu_, dt);
      r_end = ref.r_m;
      v_end = ref.v_m_s;
    }
    end_valid_ = false;  // x1 and f1 are about to be overwritten
    combine(kCoef.b, kStages, dt, x1());
    add_reference(x1(), r_end, v_end);  // Eq. VI-32
    if (const std::size_t bad = first_non_finite(x1()); bad < n_) return state_not_finite(bad, x1()[bad]);
    const double t1 = t + dt;
    if (const DerivativeStatus s = evaluate(system, t1, x1(), f1()); s != DerivativeStatus::ok)
      return derivative_failure(s, kStages + 1, t1);
    std::ranges::copy(x, x0().begin());
    std::ranges::copy(x1(), x.begin());
    t0_ = t;
    h_ = dt;
    t_end_ = t1;
    end_valid_ = true;
    dense_valid_ = true;
    return StepResult{};
  }

  // The diagnostic for a failed step from t with step dt (see step_failure_diagnostic).
  [[nodiscard]] Diagnostic failure_diagnostic(const StepResult& result, double t, double dt) const {
    return step_failure_diagnostic(result, name, kStages, t, dt);
  }

  void reset() {
    end_valid_ = false;
    dense_valid_ = false;
  }

  // The cubic Hermite interpolant of the total state over the last step, if the last call of
  // step() succeeded (and no reset() came since); valid until the next step() or reset().
  [[nodiscard]] std::optional<HermiteInterpolant> dense_output() const {
    if (!dense_valid_) return std::nullopt;
    return HermiteInterpolant(t0_, h_, part(kStages + 3), part(kStages + 5), part(kStages + 4),
                              part(kStages + 6));
  }

 private:
  std::size_t n_;
  double mu_;
  std::size_t ip_;
  std::size_t iv_;
  // k_1..k_s | z (stage deviation state) | y (stage full state) | z0 | x0 | x1 | f0 | f1
  // (f0 and f1: the system's dx/dt at x0 and x1)
  std::vector<double> work_;
  std::array<Vec3, kStages> r_ref_{};
  std::array<Vec3, kStages> v_ref_{};
  std::size_t evaluations_ = 0;
  double t0_ = 0.0;
  double h_ = 0.0;
  double t_end_ = 0.0;
  bool end_valid_ = false;    // f1 is f(t_end_, x1)
  bool dense_valid_ = false;  // the last step succeeded

  [[nodiscard]] std::span<const double> part(std::size_t p) const {
    return std::span<const double>(work_).subspan(p * n_, n_);
  }
  [[nodiscard]] std::span<double> part(std::size_t p) { return std::span<double>(work_).subspan(p * n_, n_); }
  [[nodiscard]] std::span<double> k(std::size_t i) { return part(i); }
  [[nodiscard]] std::span<double> z() { return part(kStages); }
  [[nodiscard]] std::span<double> y() { return part(kStages + 1); }
  [[nodiscard]] std::span<double> z0() { return part(kStages + 2); }
  [[nodiscard]] std::span<double> x0() { return part(kStages + 3); }
  [[nodiscard]] std::span<double> x1() { return part(kStages + 4); }
  [[nodiscard]] std::span<double> f0() { return part(kStages + 5); }
  [[nodiscard]] std::span<double> f1() { return part(kStages + 6); }

  template <typename F>
  DerivativeStatus evaluate(F& system, double t, std::span<const double> x, std::span<double> dxdt) {
    ++evaluations_;
    return system(t, x, dxdt);
  }

  // out = z0 + dt sum_{j < count} w_j k_j (a row of the array, or the weights), zero
  // coefficients skipped; the sum runs in j order for each component.
  void combine(const std::array<double, kStages>& w, std::size_t count, double dt, std::span<double> out) {
    const std::span<const double> base = part(kStages + 2);
    for (std::size_t m = 0; m < n_; ++m) {
      double acc = 0.0;
      for (std::size_t j = 0; j < count; ++j)
        if (w[j] != 0.0) acc += w[j] * work_[j * n_ + m];
      out[m] = base[m] + dt * acc;
    }
  }

  // From the system's dx/dt at the stage (in dxdt) to the deviation's rates, in place:
  // d(dr)/dt = dv (the stage's), d(dv)/dt = a_total + mu r_k / |r_k|^3 (Eq. VI-34).
  void to_deviation_rates(std::span<double> dxdt, std::span<const double> deviation, const Vec3& r_k) const {
    const double k_two_body = mu_ / (r_k.squaredNorm() * r_k.norm());
    for (std::size_t j = 0; j < 3; ++j) {
      dxdt[ip_ + j] = deviation[iv_ + j];
      dxdt[iv_ + j] += k_two_body * r_k(static_cast<Eigen::Index>(j));
    }
  }

  void add_reference(std::span<double> x, const Vec3& r_k, const Vec3& v_k) const {
    for (std::size_t j = 0; j < 3; ++j) {
      x[ip_ + j] += r_k(static_cast<Eigen::Index>(j));
      x[iv_ + j] += v_k(static_cast<Eigen::Index>(j));
    }
  }

  [[nodiscard]] static Vec3 read(std::span<const double> x, std::size_t i) { return Vec3(x[i], x[i + 1], x[i + 2]); }
};

static_assert(FixedStepper<Encke<Rk4Method>>);

}  // namespace openpost::integrators
