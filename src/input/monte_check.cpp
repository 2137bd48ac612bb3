// The $MONTE group (docs/montecarlo.md): each dispersed input names an input a search could vary,
// of an existing event, with what its distribution needs; DISCOR is a correlation matrix of the
// normal ones; each output names a variable at an existing event.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "deck_builder.hpp"
#include "input_reference.hpp"
#include "value_text.hpp"
#include "openpost/input/catalog/dispersion_inputs.hpp"
#include "openpost/input/deck_messages.hpp"

namespace openpost::input {

namespace msg = messages;

namespace {

// What DISTYP(i) needs besides DISVR and DISEV.
std::vector<InputId> needed_by(std::string_view type) {
  constexpr InputId sigma = input_id("DISSIG"), lower = input_id("DISMIN"), upper = input_id("DISMAX");
  if (type == "NORMAL") return {sigma};
  if (type == "UNIFORM") return {lower, upper};
  if (type == "TNORMAL") return {sigma, lower, upper};
  return {lower, upper, input_id("NGRID")};  // GRID
}

bool is_normal(std::string_view type) { return type == "NORMAL" || type == "TNORMAL"; }

}  // namespace

void check_monte(const BoundGroup& monte, const std::vector<Phase>& phases, UnitSystem units, bool has_search,
                 Diagnostics& out) {
  const InputSet& s = monte.values;
  const auto loc_of = [&](InputId id) -> const SourceLoc& {
    const InputValue* v = s.find(id);
    return v ? v->loc : monte.loc;
  };
  const auto key = [&](InputId id, std::size_t i) { return fmt::format("$MONTE / {}({})", input_spec(id).name, i); };
  const auto check_event = [&](InputId id, std::size_t i) -> const Phase* {
    const std::optional<double> number = s.real(id, i);
    if (!number) return &phases.front();  // the default, event 1
    const Phase* p = phase_at(phases, *number);
    if (!p)
      report(out, make_diagnostic(msg::kMonteNoSuchEvent, fmt::format("{}({})", input_spec(id).name, i), *number),
             loc_of(id), key(id, i), expected_event_numbers(phases));
    return p;
  };

  constexpr InputId kDispersed = input_id("DISVR");
  constexpr InputId kType = input_id("DISTYP");
  const std::size_t n = s.element_count(kDispersed);
  if (n == 0 && !monte.was_assigned(kDispersed))
    report(out, make_diagnostic(msg::kMonteNoDispersion), monte.loc, "$MONTE", "DISVR = '<input>', ... with DISEV = <event>, ...");
  double samples = static_cast<double>(s.integer_or_default(input_id("NSAMP")));
  std::map<std::pair<std::string, double>, std::size_t> dispersed;  // (input, event): i
  std::vector<bool> normal(n, false);
  for (std::size_t i = 1; i <= n; ++i) {
    const Scalar* name = s.element(kDispersed, i);
    if (!name) continue;
    const Phase* phase = check_event(input_id("DISEV"), i);
    const std::string type = s.text_or_default(kType, i);
    normal[i - 1] = is_normal(type);
    bool complete = true;
    for (const InputId needed : needed_by(type)) {
      if (s.element(needed, i)) continue;
      complete = false;
      const std::string_view name_needed = input_spec(needed).name;
      report(out, make_diagnostic(msg::kMonteIncomplete, i, type, name_needed, i), loc_of(kType), key(kType, i),
             fmt::format("{}({}) = <value>", name_needed, i));
    }
    const std::optional<double> lower = s.real(input_id("DISMIN"), i), upper = s.real(input_id("DISMAX"), i);
    if (type != "NORMAL" && lower && upper && !(*lower < *upper))
      report(out, make_diagnostic(msg::kMonteBoundsCrossed, i, i, i), loc_of(input_id("DISMIN")),
             key(input_id("DISMIN"), i), fmt::format("DISMIN({}) < DISMAX({})", i, i));
    if (type == "GRID" && complete) samples *= static_cast<double>(*s.integer(input_id("NGRID"), i));
    const auto ref = parse_input_reference(std::get<std::string>(*name));
    if (!phase || !ref) continue;
    const InputSpec& spec = input_spec(ref->input);
    if (const auto [it, fresh] = dispersed.emplace(std::pair{std::get<std::string>(*name), phase->event_number}, i); !fresh)
      report(out, make_diagnostic(msg::kMonteDispersedTwice, it->second, i, std::get<std::string>(*name), phase->event_number),
             loc_of(kDispersed), key(kDispersed, i), "each input of an event dispersed once");
    if (spec.scope == Scope::first_event && phase != &phases.front()) {
      report(out, make_diagnostic(msg::kMonteInputNotAtEvent, i, std::get<std::string>(*name), phase->event_number),
             loc_of(input_id("DISEV")), key(input_id("DISEV"), i), fmt::format("DISEV({}) = {}", i, phases.front().event_number));
      continue;
    }
    // The ends of a range lie in the input's own range (a sample outside it fails, recorded).
    for (const InputId given : {input_id("DISMIN"), input_id("DISMAX")}) {
      const std::optional<double> value = s.real(given, i);
      if (!value || type == "NORMAL") continue;
      const bool below = spec.min_exclusive ? *value <= spec.min_si : *value < spec.min_si;
      if (below || *value > spec.max_si)
        report(out,
               make_diagnostic(msg::kMonteValueOutOfRange, input_spec(given).name, i,
                               from_si(*value, spec.dimension, units), spec.name, i),
               loc_of(given), key(given, i), expectation(spec, spec.dimension, units));
    }
    if (is_normal(type) && !phase->inputs.real(ref->input, ref->element))
      report(out, make_diagnostic(msg::kMonteNoNominal, i, std::get<std::string>(*name), phase->event_number),
             loc_of(kDispersed), key(kDispersed, i), fmt::format("a value of {} at event {}", spec.name, phase->event_number));
  }
  if (samples > catalog::kMaxSamples)
    report(out, make_diagnostic(msg::kMonteTooManySamples, samples, catalog::kMaxSamples), loc_of(input_id("NSAMP")),
           "$MONTE / NSAMP", fmt::format("at most {} samples in all", catalog::kMaxSamples));

  // DISCOR: symmetric, unit diagonal, positive definite, and only between normal inputs.
  constexpr InputId kCorrelation = input_id("DISCOR");
  if (s.has(kCorrelation)) {
    const std::size_t rows = catalog::kMaxDispersions;
    Eigen::MatrixXd c = Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    std::string problem;
    for (std::size_t i = 1; i <= rows && problem.empty(); ++i)
      for (std::size_t k = 1; k <= rows && problem.empty(); ++k) {
        const std::optional<double> value = s.real(kCorrelation, (i - 1) + (k - 1) * rows + 1);
        if (!value) continue;
        if (i > n || k > n) {
          problem = fmt::format("DISCOR({},{}) is given but there are {} dispersed inputs", i, k, n);
        } else if (i == k && *value != 1.0) {
          problem = fmt::format("DISCOR({},{}) = {} on the diagonal, which must be 1", i, k, *value);
        } else if (i != k && *value != 0.0 && !(normal[i - 1] && normal[k - 1])) {
          problem = fmt::format("DISCOR({},{}) correlates DISVR({}) or DISVR({}), which is not NORMAL or TNORMAL", i, k, i, k);
        } else {
          c(static_cast<Eigen::Index>(i - 1), static_cast<Eigen::Index>(k - 1)) = *value;
        }
      }
    // A correlation given once, (i,k) or (k,i), stands for both; given twice, alike.
    for (Eigen::Index i = 0; i < c.rows() && problem.empty(); ++i)
      for (Eigen::Index k = i + 1; k < c.cols() && problem.empty(); ++k) {
        const double a = c(i, k), b = c(k, i);
        if (a != 0.0 && b != 0.0 && a != b)
          problem = fmt::format("DISCOR({},{}) = {} and DISCOR({},{}) = {} differ", i + 1, k + 1, a, k + 1, i + 1, b);
        c(i, k) = c(k, i) = a != 0.0 ? a : b;
      }
    if (problem.empty() && c.llt().info() != Eigen::Success)
      problem = "it is not positive definite (no set of samples can have these correlations)";
    if (!problem.empty())
      report(out, make_diagnostic(msg::kMonteCorrelation, problem), loc_of(kCorrelation), "$MONTE / DISCOR",
             "a symmetric matrix with 1 on the diagonal, positive definite, between NORMAL or TNORMAL inputs");
  }

  constexpr InputId kOutput = input_id("MCVR");
  const std::size_t outputs = s.element_count(kOutput);
  if (outputs == 0 && !monte.was_assigned(kOutput))
    report(out, make_diagnostic(msg::kMonteNoOutput), monte.loc, "$MONTE", "MCVR = '<variable>', ... with MCEV = <event>, ...");
  for (std::size_t j = 1; j <= outputs; ++j)
    if (s.element(kOutput, j) && s.real(input_id("MCEV"), j)) check_event(input_id("MCEV"), j);
  if (s.logical_or_default(input_id("RETARG")) && !has_search)
    report(out, make_diagnostic(msg::kMonteRetargetNoSearch), loc_of(input_id("RETARG")), "$MONTE / RETARG",
           "a $SEARCH group, or RETARG = .FALSE.");
}

}  // namespace openpost::input
