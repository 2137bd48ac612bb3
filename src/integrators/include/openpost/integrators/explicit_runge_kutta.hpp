#pragma once
// A fixed-step explicit Runge-Kutta stepper for any Butcher array (manual Section VI,
// "Integration Methods", p. VI-12), satisfying FixedStepper (stepper.hpp). Rk4 (rk4.hpp) and
// Shanks8 (shanks8.hpp) are its two instances.
//
// A step evaluates the s stages, forms x1 = x + dt sum b_i k_i, checks that x1 is finite, and
// evaluates f(t + dt, x1) for the dense output (hermite_interpolant.hpp). That end-point
// derivative is the first stage of the next step when the next step starts where this one ended
// (the same t + dt and bit for bit the same state), so a run of steps costs s evaluations per
// step plus one. The stepper cannot see a change of the system itself: call reset() whenever the
// system changes (a phase start), which drops the reuse and the dense output.
//
// The workspace (s + 4 vectors of the state dimension) is allocated at construction; step()
// allocates nothing.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "openpost/integrators/butcher_tableau.hpp"
#include "openpost/integrators/hermite_interpolant.hpp"
#include "openpost/integrators/step_result.hpp"
#include "openpost/integrators/system.hpp"

namespace openpost::integrators {

namespace detail {
// Throws std::invalid_argument naming the method and both sizes (a caller's bug, not a run
// condition).
[[noreturn]] void throw_state_size_mismatch(std::string_view method, std::size_t expected,
                                            std::size_t given);
}  // namespace detail

// Method: a type with static constexpr `name`, `order` and `tableau` (a ButcherTableau<S>).
template <typename Method>
class ExplicitRungeKutta {
  static_assert(is_consistent(Method::tableau),
                "the Butcher array must be explicit, its rows must sum to c and its weights to 1");
  static constexpr std::size_t kStages = Method::tableau.c.size();
  static constexpr TableauValues<kStages> kCoef{Method::tableau};

 public:
  static constexpr std::string_view name = Method::name;
  static constexpr int order = Method::order;
  static constexpr std::size_t stages = kStages;

  explicit ExplicitRungeKutta(std::size_t dimension)
      : n_(dimension), work_((kStages + 4) * dimension) {}

  [[nodiscard]] std::size_t dimension() const { return n_; }

  // Advances x from t to t + dt (dt may be negative). On failure x is unchanged and the result
  // says which evaluation failed, or which component is not finite. Throws std::invalid_argument
  // only if x.size() != dimension().
  StepResult step(System auto&& system, double t, std::span<double> x, double dt) {
    if (x.size() != n_) detail::throw_state_size_mismatch(name, n_, x.size());
    const bool reuse = end_valid_ && t == t_end_ && math::same_bits(x, x1());
    dense_valid_ = false;
    if (reuse) {
      std::ranges::copy(f1(), k(0).begin());
    } else if (const DerivativeStatus s = system(t, std::span<const double>(x), k(0));
               s != DerivativeStatus::ok) {
      return derivative_failure(s, 1, t);
    }
    StepResult failed;
    const bool stages_ok = [&]<std::size_t... I>(std::index_sequence<I...>) {
      return (stage<I + 1>(system, t, x, dt, failed) && ...);
    }(std::make_index_sequence<kStages - 1>{});
    if (!stages_ok) return failed;
    end_valid_ = false;  // x1 and f1 are about to be overwritten
    combine<kStages>(std::make_index_sequence<kStages>{}, x, dt, x1());
    if (const std::size_t bad = first_non_finite(x1()); bad < n_) return state_not_finite(bad, x1()[bad]);
    const double t1 = t + dt;
    if (const DerivativeStatus s = system(t1, std::span<const double>(x1()), f1());
        s != DerivativeStatus::ok) {
      return derivative_failure(s, kStages + 1, t1);
    }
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

  // The cubic Hermite interpolant over the last step, if the last call of step() succeeded
  // (and no reset() came since); valid until the next step() or reset().
  [[nodiscard]] std::optional<HermiteInterpolant> dense_output() const {
    if (!dense_valid_) return std::nullopt;
    return HermiteInterpolant(t0_, h_, part(kStages + 1), part(0), part(kStages + 2),
                              part(kStages + 3));
  }

 private:
  std::size_t n_;
  std::vector<double> work_;  // k_1..k_s | stage state y | x0 | x1 | f1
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
  [[nodiscard]] std::span<double> y() { return part(kStages); }
  [[nodiscard]] std::span<double> x0() { return part(kStages + 1); }
  [[nodiscard]] std::span<double> x1() { return part(kStages + 2); }
  [[nodiscard]] std::span<double> f1() { return part(kStages + 3); }

  // Row I of the array: a_Ij for I < s, the weights b_j for I = s.
  template <std::size_t I, std::size_t J>
  static constexpr double weight() {
    if constexpr (I < kStages) return kCoef.a[I][J];
    else return kCoef.b[J];
  }

  // out = x + dt * sum_{j < I} weight<I, j> k_j. The stages and weights are unrolled at compile
  // time and the zero coefficients drop out (17 of Shanks' 66 a_ij and 4 of its 12 b_i); the
  // sum runs in j order for each component.
  template <std::size_t I, std::size_t... J>
  void combine(std::index_sequence<J...>, std::span<const double> x, double dt, std::span<double> out) {
    const double* stages_k = work_.data();  // k_j starts at stages_k + j * n_
    for (std::size_t m = 0; m < n_; ++m) {
      double acc = 0.0;
      (
          [&] {
            if constexpr (weight<I, J>() != 0.0) acc += weight<I, J>() * stages_k[J * n_ + m];
          }(),
          ...);
      out[m] = x[m] + dt * acc;
    }
  }

  // Stage I (0-based, I >= 1): k_I = f(t + c_I dt, x + dt sum_j a_Ij k_j); false on failure,
  // with the failure in `failed`.
  template <std::size_t I, typename F>
  bool stage(F& system, double t, std::span<const double> x, double dt, StepResult& failed) {
    combine<I>(std::make_index_sequence<I>{}, x, dt, y());
    const double t_i = t + kCoef.c[I] * dt;
    const DerivativeStatus s = system(t_i, std::span<const double>(y()), k(I));
    if (s == DerivativeStatus::ok) return true;
    failed = derivative_failure(s, I + 1, t_i);
    return false;
  }

};

}  // namespace openpost::integrators
