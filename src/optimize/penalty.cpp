#include "openpost/optimize/penalty.hpp"

#include <fmt/format.h>

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "openpost/optimize/active_set.hpp"
#include "openpost/optimize/deflection.hpp"
#include "ray.hpp"

namespace openpost::optimize {
namespace {

constexpr double kLongestStep = 10.0;
constexpr double kWeightGrowth = 10.0;     // W's factor after a minimization that leaves a constraint unmet
constexpr double kHeaviestWeight = 1e12;   // W at most this many times PENWT
constexpr std::size_t kStalledIterations = 3;  // iterations in a row that change nothing, then it ends
constexpr double kInexactMinimization = 1e-3;  // of W e'e: P2 minimized enough to raise W

class PenaltySearch {
 public:
  PenaltySearch(const Model& model, const ProblemSpec& spec, const SearchSettings& settings, PenaltyDirection kind)
      : problem_(model, spec, settings.stop, settings.on_failure),
        settings_(settings),
        kind_(kind),
        weight_(settings.penalty_weight),
        deflection_(static_cast<Eigen::Index>(problem_.variable_count())) {}

  SearchResult run() {
    StartPoint start = evaluate_start(problem_);
    if (start.failed) return std::move(*start.failed);
    WeightedPoint point = std::move(start.point);
    // From a start that violates the constraints, the first weight balances the penalty with the
    // cost there, W e'e = |P| (as ALGENCAN's first weight does; Birgin and Martinez, "Practical
    // Augmented Lagrangian Methods", 2014, section 12.4), if that is below PENWT: a weight no
    // larger than the constraints need keeps P2 as well conditioned as it can be, and it grows
    // until they are met.
    const double squared_violation = (penalized(point) - point.cost) / weight_;
    if (problem_.scaling().spec().cost && squared_violation > 0.0 && point.cost != 0.0)
      weight_ = std::min(weight_, std::abs(point.cost) / squared_violation);
    report(iteration_report(problem_, 0, point, point));
    const PointFunction p2 = [&](const WeightedPoint& p) -> std::optional<double> { return penalized(p); };
    const auto n = static_cast<Eigen::Index>(problem_.variable_count());
    Eigen::VectorXd previous_gradient, previous_direction, previous_w;
    std::vector<bool> previous_free;
    double distance = settings_.optimization_step;  // of the last accepted step
    std::size_t since_restart = 0;
    std::size_t unchanged = 0;   // iterations in a row that changed P2 and w by less than COSTTL and INDVTL
    bool restart_next = true;    // a new weight, or an accelerated direction that failed
    for (std::size_t iteration = 1; iteration <= settings_.max_iterations; ++iteration) {
      const Sensitivities s = problem_.sensitivities(point, settings_.differences, settings_.threads);
      if (s.failure)
        return result_at(problem_, point, false, fmt::format("a perturbed trajectory failed: {}", *s.failure), iteration - 1);
      // P2 minimized at this weight: with every constraint met the search has converged; otherwise
      // the weight grows and P2 is minimized again from here.
      std::vector<bool> free;
      Eigen::VectorXd gradient;
      for (;;) {
        gradient = penalized_gradient(point, s, free);
        remaining_ = remaining_decrease(point, s, free, gradient);
        const bool met = all_met(problem_.scaling(), point.constraints);
        // Where the constraints are not met the minimization need not be finished: the weight
        // grows once what is left to gain is a small part of the penalty (Conn, Gould and Toint's
        // inexact inner minimizations, here a thousandth).
        const double enough = met ? settings_.cost_tolerance
                                  : std::max(settings_.cost_tolerance, kInexactMinimization * (penalized(point) - point.cost));
        if (remaining_ > enough) break;
        if (met)
          return result_at(problem_, point, true,
                           fmt::format("P2 is stationary (its predicted decrease {:.3g} < COSTTL) and every constraint "
                                       "is met; W = {:.3g}",
                                       remaining_, weight_),
                           iteration - 1);
        if (weight_ >= kHeaviestWeight * settings_.penalty_weight)
          return result_at(problem_, point, false,
                           fmt::format("a constraint is not met at P2's minimum with W = {:.3g}, {:.0e} times PENWT", weight_,
                                       kHeaviestWeight),
                           iteration - 1);
        weight_ *= kWeightGrowth;
        restart_next = true;
      }
      const bool restart = restart_next || previous_free != free || since_restart >= problem_.variable_count();
      Eigen::VectorXd direction = -gradient;
      if (kind_ == PenaltyDirection::conjugate_gradient && !restart && previous_gradient.squaredNorm() > 0.0)
        direction += gradient.squaredNorm() / previous_gradient.squaredNorm() * previous_direction;
      if (kind_ == PenaltyDirection::davidon) {
        if (restart || previous_w.size() == 0)
          deflection_.reset();
        else
          deflection_.update(as_vector(point.w) - previous_w, gradient - previous_gradient);
        direction = -deflection_.apply(gradient);
      }
      for (Eigen::Index i = 0; i < n; ++i)
        if (!free[static_cast<std::size_t>(i)]) direction(i) = 0.0;
      if (!(direction.dot(gradient) < 0.0) ||
          !variables_leaving_bounds(problem_.scaling(), point.w, direction, free).empty()) {
        direction = -gradient;
        deflection_.reset();
      }
      since_restart = restart ? 1 : since_restart + 1;
      previous_gradient = gradient;
      previous_w = as_vector(point.w);
      previous_free = free;
      restart_next = false;
      if (direction.norm() == 0.0)
        return result_at(problem_, point, false, "the gradient of P2 vanishes on the free variables, but a constraint is not met",
                         iteration - 1);

      // The first trial: the quasi-Newton step once Davidon's matrix has curvature, else as long
      // as the last step (OPTSTP at first); no step longer than ten of those or ten OPTSTP.
      const auto step_along = [&](const Eigen::VectorXd& d, bool quasi_newton) {
        const double longest = kLongestStep * std::max(distance, settings_.optimization_step) / d.norm();
        const double first = quasi_newton ? std::min(1.0, longest) : distance / d.norm();
        return minimize_along_ray(problem_, point, d, p2, penalized(point), d.dot(gradient), first, longest,
                                  LineSearchKind::bracketing);
      };
      const bool accelerated = (direction + gradient).norm() > 0.0;
      RayStep step = step_along(direction, kind_ == PenaltyDirection::davidon && deflection_.informed() && accelerated);
      if (!step.point && accelerated) {  // an accelerated direction that lowers nothing: steepest descent
        direction = -gradient;
        deflection_.reset();
        restart_next = true;
        step = step_along(direction, false);
      }
      previous_direction = direction;
      if (!step.point) {
        std::string reason = "no step along -grad P2 lowers P2, which is not stationary";
        if (step.failure) reason += fmt::format(" (a trial trajectory failed: {})", *step.failure);
        return stalled(point, iteration, reason);
      }
      const double change = std::abs(penalized(*step.point) - penalized(point));
      IterationReport r = iteration_report(problem_, iteration, point, *step.point);
      r.optimization_step = step.length;
      report(r);
      distance = step.length;
      point = std::move(*step.point);
      unchanged = change < settings_.cost_tolerance && r.step < settings_.variable_tolerance ? unchanged + 1 : 0;
      if (unchanged >= kStalledIterations)
        return stalled(point, iteration,
                       fmt::format("P2 and the variables changed less than COSTTL and INDVTL in {} iterations, but P2 is "
                                   "not stationary",
                                   kStalledIterations));
    }
    return result_at(problem_, point, false, fmt::format("MAXITR iterations reached (W = {:.3g})", weight_),
                     settings_.max_iterations);
  }

 private:
  [[nodiscard]] double penalized(const WeightedPoint& p) const {
    double sum = 0.0;
    for (std::size_t j = 0; j < p.constraints.size(); ++j) {
      const double e = problem_.scaling().violation(j, p.constraints[j]);
      sum += e * e;
    }
    return p.cost + weight_ * sum;  // Eq. VIII-50
  }

  // grad P2 = grad P + 2 W sum_j e_j grad g_j over the free variables (0 for a variable held on a
  // bound that steepest descent would cross); `free` says which are.
  [[nodiscard]] Eigen::VectorXd penalized_gradient(const WeightedPoint& p, const Sensitivities& s,
                                                   std::vector<bool>& free) const {
    const Scaling& scaling = problem_.scaling();
    Eigen::VectorXd gradient = s.cost_gradient;
    for (std::size_t j = 0; j < p.constraints.size(); ++j)
      gradient += 2.0 * weight_ * scaling.violation(j, p.constraints[j]) *
                  s.jacobian.row(static_cast<Eigen::Index>(j)).transpose();
    free.assign(problem_.variable_count(), true);
    for (std::size_t i : variables_leaving_bounds(scaling, p.w, -gradient, free)) free[i] = false;
    for (std::size_t i = 0; i < free.size(); ++i)
      if (!free[i]) gradient(static_cast<Eigen::Index>(i)) = 0.0;
    return gradient;
  }

  // How much lower P2's minimum is predicted to be: half the Newton decrement r' B^-1 r of the
  // gradient r, with B = I + 2 W A'A the Gauss-Newton curvature of the penalty across the rows A
  // of the constraints that shape it here (every equality, every violated inequality, and a met
  // one within a tolerance of its bound that -r would cross), unit curvature (the scaled cost's,
  // POST's scaling) along the rest. With A = U S V' (thin SVD): r' B^-1 r = |r_T|^2 + sum_i
  // (v_i'r)^2 / (1 + 2 W s_i^2), r_T = (I - V V') r the part along the constraints' tangent space,
  // which is that of grad P alone (the penalty's gradient lies in the span of A's rows), so a large
  // W e'e's gradient does not cancel in it.
  [[nodiscard]] double remaining_decrease(const WeightedPoint& p, const Sensitivities& s,
                                          const std::vector<bool>& free, const Eigen::VectorXd& gradient) const {
    const Scaling& scaling = problem_.scaling();
    const auto n = static_cast<Eigen::Index>(problem_.variable_count());
    Eigen::VectorXd cost_gradient = s.cost_gradient;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!free[static_cast<std::size_t>(i)]) cost_gradient(i) = 0.0;
    std::vector<Eigen::VectorXd> rows;
    for (std::size_t j = 0; j < p.constraints.size(); ++j) {
      Eigen::VectorXd row = s.jacobian.row(static_cast<Eigen::Index>(j)).transpose();
      for (Eigen::Index i = 0; i < n; ++i)
        if (!free[static_cast<std::size_t>(i)]) row(i) = 0.0;
      const bool equality = scaling.spec().constraints[j].kind == ConstraintKind::equal;
      if (equality || scaling.violation(j, p.constraints[j]) != 0.0 ||
          (p.constraints[j] <= 1.0 && gradient.dot(row) > 0.0))
        rows.push_back(std::move(row));
    }
    if (rows.empty()) return 0.5 * gradient.squaredNorm();
    Eigen::MatrixXd a(static_cast<Eigen::Index>(rows.size()), n);
    for (std::size_t k = 0; k < rows.size(); ++k) a.row(static_cast<Eigen::Index>(k)) = rows[k].transpose();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinV);
    const Eigen::VectorXd& sv = svd.singularValues();
    Eigen::Index rank = 0;
    while (rank < sv.size() && sv(rank) > 1e-12 * sv(0)) ++rank;
    const Eigen::MatrixXd v = svd.matrixV().leftCols(rank);
    const Eigen::VectorXd tangent = cost_gradient - v * (v.transpose() * cost_gradient);
    const Eigen::VectorXd along = v.transpose() * gradient;
    double twice = tangent.squaredNorm();
    for (Eigen::Index i = 0; i < rank; ++i) twice += along(i) * along(i) / (1.0 + 2.0 * weight_ * sv(i) * sv(i));
    return 0.5 * twice;
  }

  // The search ends short of P2's minimum.
  SearchResult stalled(const WeightedPoint& point, std::size_t iterations, std::string reason) const {
    reason += fmt::format(" (its predicted decrease {:.3g} > COSTTL; W = {:.3g})", remaining_, weight_);
    if (!all_met(problem_.scaling(), point.constraints)) reason += "; a constraint is not met";
    return result_at(problem_, point, false, reason, iterations);
  }

  void report(const IterationReport& r) const {
    if (settings_.on_iteration) settings_.on_iteration(r);
  }

  WeightedProblem problem_;
  const SearchSettings& settings_;
  PenaltyDirection kind_;
  double weight_;            // W, from PENWT, raised until P2's minimum meets every constraint
  double remaining_ = 0.0;   // the predicted decrease to P2's minimum at the last iteration's start
  Deflection deflection_;
};

}  // namespace

SearchResult solve_penalty(const Model& model, const ProblemSpec& spec, const SearchSettings& settings,
                           PenaltyDirection direction) {
  return PenaltySearch(model, spec, settings, direction).run();
}

}  // namespace openpost::optimize
