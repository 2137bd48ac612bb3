#include "openpost/optimize/line_search.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace openpost::optimize {
namespace {

// a0 + a1 x + a2 x^2 + a3 x^3 (a3 = 0 for a quadratic).
using Polynomial = std::array<double, 4>;

double value_of(const Polynomial& a, double x) { return a[0] + x * (a[1] + x * (a[2] + x * a[3])); }

// A condition of a fit: p(x) = value, or p'(x) = value.
struct Condition {
  double x;
  double value;
  bool slope = false;
};

// The polynomial of degree (conditions - 1) meeting the conditions: the manual's closed forms
// (VIII-61, VIII-63, VIII-65, VIII-67) are the solutions of these small linear systems.
std::optional<Polynomial> fit(std::initializer_list<Condition> conditions) {
  const auto n = static_cast<Eigen::Index>(conditions.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b(n);
  Eigen::Index row = 0;
  for (const Condition& c : conditions) {
    for (Eigen::Index k = 0; k < n; ++k) {
      const auto power = static_cast<double>(k);
      if (!c.slope)
        a(row, k) = std::pow(c.x, power);
      else if (k > 0)
        a(row, k) = power * std::pow(c.x, power - 1.0);
    }
    b(row++) = c.value;
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::VectorXd x = lu.solve(b);
  if (!x.allFinite()) return std::nullopt;
  Polynomial p{};
  for (Eigen::Index k = 0; k < n; ++k) p[static_cast<std::size_t>(k)] = x(k);
  return p;
}

// The local minimizer of a quadratic or cubic (VIII-62, VIII-64, VIII-66, VIII-68): the root of
// p' = a1 + 2 a2 x + 3 a3 x^2 where p'' > 0, written -a1 / (a2 + sqrt(a2^2 - 3 a1 a3)) so that it
// stays accurate as a3 -> 0 (where it becomes -a1 / 2 a2); none where p has no minimum.
std::optional<double> minimizer(const Polynomial& a) {
  const double discriminant = a[2] * a[2] - 3.0 * a[1] * a[3];
  if (discriminant < 0.0) return std::nullopt;
  const double denominator = a[2] + std::sqrt(discriminant);
  if (!(denominator > 0.0)) return std::nullopt;
  const double x = -a[1] / denominator;
  return std::isfinite(x) ? std::optional(x) : std::nullopt;
}

class Sequence {
 public:
  Sequence(const LineFunction& f, double value_at_0, double max_step, const LineSearchSettings& settings)
      : f_(f), value_at_0_(value_at_0), max_step_(max_step), settings_(settings) {
    samples_.emplace_back(0.0, value_at_0);
  }

  // f at a step kept in (0, max_step]; nothing when it fails. A step tried before is not tried again
  // (a cut back onto a failed trial, say).
  std::optional<double> sample(double step) {
    if (std::ranges::find(failed_, step) != failed_.end()) return std::nullopt;
    const auto known = std::ranges::find(samples_, step, &std::pair<double, double>::first);
    if (known != samples_.end()) return known->second;
    ++result_.evaluations;
    const std::optional<double> value = f_(step);
    if (!value || !std::isfinite(*value)) {
      ++result_.failures;
      failed_.push_back(step);
      return std::nullopt;
    }
    samples_.emplace_back(step, *value);
    return value;
  }
  [[nodiscard]] double bounded(double step) const { return std::clamp(step, max_step_ * 1e-12, max_step_); }
  [[nodiscard]] bool same_step(double a, double b) const {
    return std::abs(a - b) <= settings_.step_agreement * std::max(std::abs(a), std::abs(b));
  }
  [[nodiscard]] bool good_fit(const Polynomial& p, double step, double value) const {
    return std::abs(value_of(p, step) - value) <= settings_.fit_agreement * std::abs(value_at_0_ - value);
  }
  [[nodiscard]] const std::pair<double, double>& lowest() const {
    return *std::ranges::min_element(samples_, {}, &std::pair<double, double>::second);
  }
  // The three samples, in ascending steps, around the first that is lower than the next (VIII-65).
  [[nodiscard]] std::array<std::pair<double, double>, 3> bracket() const {
    std::vector<std::pair<double, double>> sorted = samples_;
    std::ranges::sort(sorted);
    std::size_t i = 0;
    while (i + 1 < sorted.size() && sorted[i].second >= sorted[i + 1].second) ++i;
    const std::size_t first = std::min(i == 0 ? 0 : i - 1, sorted.size() - 3);
    return {sorted[first], sorted[first + 1], sorted[first + 2]};
  }
  // Steps cut by 4 from the smallest tried until f falls below f(0), when nothing has yet.
  void cut_until_lower(double from) {
    double step = from;
    for (std::size_t cut = 0; cut < settings_.max_cuts && lowest().first == 0.0; ++cut) {
      step /= 4.0;
      static_cast<void>(sample(step));
    }
  }
  LineSearchResult finish() {
    std::tie(result_.step, result_.value) = lowest();
    return result_;
  }
  [[nodiscard]] std::size_t sample_count() const { return samples_.size(); }

 private:
  const LineFunction& f_;
  double value_at_0_;
  double max_step_;
  const LineSearchSettings& settings_;
  std::vector<std::pair<double, double>> samples_;  // (step, f)
  std::vector<double> failed_;                      // steps where f failed
  LineSearchResult result_;
};

}  // namespace

LineSearchResult minimize_along_line(const LineFunction& f, double value_at_0, double slope_at_0, double first_step,
                                     double max_step, const LineSearchSettings& settings) {
  Sequence s(f, value_at_0, max_step, settings);
  // The first trial, cut back while it fails.
  double x0 = s.bounded(first_step);
  std::optional<double> f0 = s.sample(x0);
  for (std::size_t cut = 0; !f0 && cut < settings.max_cuts; ++cut) f0 = s.sample(x0 /= 4.0);
  if (!f0) return s.finish();

  // p1 (VIII-61, VIII-62); without a minimum, the step grows (or shrinks) by 4.
  const std::optional<Polynomial> p1 = fit({{0.0, value_at_0}, {0.0, slope_at_0, true}, {x0, *f0}});
  const std::optional<double> m1 = p1 ? minimizer(*p1) : std::nullopt;
  // A minimizer below a tenth of the trial is taken at that tenth (the safeguard of Nocedal and
  // Wright, "Numerical Optimization", 2nd ed., section 3.5): a trial across a steep wall (a
  // penalized constraint's) makes the quadratic's minimum crawl to 0, step after step.
  const double x1 = s.bounded(m1 ? std::max(*m1, 0.1 * x0) : (*f0 < value_at_0 ? 4.0 * x0 : x0 / 4.0));
  if (s.same_step(x1, x0)) return s.finish();
  const std::optional<double> f1 = s.sample(x1);
  if (!f1 || (m1 && s.good_fit(*p1, x1, *f1))) {
    s.cut_until_lower(std::min(x0, x1));
    return s.finish();
  }

  // p2 (VIII-63, VIII-64).
  double last = x1;
  if (const std::optional<Polynomial> p2 = fit({{0.0, value_at_0}, {0.0, slope_at_0, true}, {x0, *f0}, {x1, *f1}})) {
    if (const std::optional<double> m2 = minimizer(*p2)) {
      const double x2 = s.bounded(std::max(*m2, 0.1 * std::min(x0, x1)));
      if (s.same_step(x2, x1)) return s.finish();
      const std::optional<double> f2 = s.sample(x2);
      if (!f2 || s.good_fit(*p2, x2, *f2)) {
        s.cut_until_lower(std::min(x0, x1));
        return s.finish();
      }
      last = x2;
    }
  }

  // p3 (VIII-65, VIII-66) through the three samples around the first local minimum, then p4
  // (VIII-67, VIII-68) through those and p3's minimizer.
  const auto [a, b, c] = s.bracket();
  const std::optional<Polynomial> p3 = fit({{a.first, a.second}, {b.first, b.second}, {c.first, c.second}});
  const std::optional<double> m3 = p3 ? minimizer(*p3) : std::nullopt;
  if (m3 && !s.same_step(s.bounded(*m3), last)) {
    const double x3 = s.bounded(*m3);
    const std::optional<double> f3 = s.sample(x3);
    if (f3 && !s.good_fit(*p3, x3, *f3)) {
      const std::optional<Polynomial> p4 =
          fit({{a.first, a.second}, {b.first, b.second}, {c.first, c.second}, {x3, *f3}});
      const std::optional<double> m4 = p4 ? minimizer(*p4) : std::nullopt;
      if (m4 && !s.same_step(s.bounded(*m4), x3)) static_cast<void>(s.sample(s.bounded(*m4)));
    }
  }
  s.cut_until_lower(std::min(x0, x1));
  return s.finish();
}

LineSearchResult bracket_minimum_along_line(const LineFunction& f, double value_at_0, double slope_at_0,
                                            double first_step, double max_step, const BracketingSettings& settings) {
  const double infinite = std::numeric_limits<double>::infinity();  // a failed trial's f
  std::vector<std::pair<double, double>> samples{{0.0, value_at_0}};
  LineSearchResult result;
  // f at a step, infinite where it fails.
  const auto sample = [&](double step) {
    ++result.evaluations;
    const std::optional<double> value = f(step);
    if (!value || !std::isfinite(*value)) {
      ++result.failures;
      return infinite;
    }
    samples.emplace_back(step, *value);
    return *value;
  };
  const auto lowest = [&] {
    std::tie(result.step, result.value) = *std::ranges::min_element(samples, {}, &std::pair<double, double>::second);
    return result;
  };
  const auto budget = [&] { return result.evaluations < settings.max_evaluations; };
  const double shortest = max_step * 1e-15;

  // A step below f(0), cut back from the first trial; each trial cut is an upper end.
  double b = std::clamp(first_step, shortest, max_step);
  double fb = sample(b);
  double c = 0.0;
  double fc = infinite;
  bool bracketed = false;
  while (!(fb < value_at_0)) {
    c = b;
    fc = fb;
    bracketed = true;
    double next = b / 4.0;
    if (std::isfinite(fb)) {
      const double curvature = fb - value_at_0 - slope_at_0 * b;  // a2 b^2 of the quadratic
      const double m = curvature > 0.0 ? -slope_at_0 * b * b / (2.0 * curvature) : 0.5 * b;
      next = std::clamp(m, settings.least_cut * b, 0.5 * b);
    }
    b = next;
    if (b < shortest || !budget()) return lowest();
    fb = sample(b);
  }
  double a = 0.0;
  double fa = value_at_0;
  // While f still falls, longer steps.
  while (!bracketed) {
    if (b >= max_step || !budget()) return lowest();
    const double next = std::min(max_step, settings.growth * b);
    const double fn = sample(next);
    if (fn >= fb) {
      c = next;
      fc = fn;
      bracketed = true;
    } else {
      a = b;
      fa = fb;
      b = next;
      fb = fn;
    }
  }
  // Narrow a < b < c, f(b) < f(a) and f(b) <= f(c) (Brent 1973, chapter 5).
  constexpr double kGolden = 0.3819660112501051;  // (3 - sqrt 5) / 2
  double d = 0.0;  // the last step from b
  double e = 0.0;  // the one before
  std::array<double, 2> widths{infinite, infinite};  // c - a one and two steps ago
  while (budget() && c - a > settings.tolerance * b) {
    const double gap = 0.25 * settings.tolerance * b;
    bool parabolic = false;
    // The parabola through the three is taken only while its steps shrink to less than half the
    // step before last and the bracket has halved over the last two steps (a parabola through a
    // steep wall's sample creeps along the other side); otherwise a golden section of the larger part.
    const bool shrinking = c - a <= 0.5 * widths[1];
    widths = {c - a, widths[0]};
    if (std::abs(e) > gap && std::isfinite(fc) && (shrinking || !std::isfinite(widths[1]))) {
      const double p = (b - a) * (b - a) * (fb - fc) - (b - c) * (b - c) * (fb - fa);
      const double q = 2.0 * ((b - a) * (fb - fc) - (b - c) * (fb - fa));
      const double step = q != 0.0 ? -p / q : std::numeric_limits<double>::infinity();
      if (std::abs(step) < 0.5 * std::abs(e) && b + step > a + gap && b + step < c - gap) {
        e = d;
        d = step;
        parabolic = true;
      }
    }
    if (!parabolic) {
      e = b >= 0.5 * (a + c) ? a - b : c - b;
      d = kGolden * e;
    }
    if (std::abs(d) < gap) d = d > 0.0 ? gap : -gap;
    const double u = b + d;
    const double fu = sample(u);
    if (fu < fb) {
      if (u > b) {
        a = b;
        fa = fb;
      } else {
        c = b;
        fc = fb;
      }
      b = u;
      fb = fu;
    } else if (u > b) {
      c = u;
      fc = fu;
    } else {
      a = u;
      fa = fu;
    }
  }
  return lowest();
}

}  // namespace openpost::optimize
