#include "nesc_comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <span>

#include "time_lookup.hpp"

namespace openpost::validation {

namespace {

// A file's time column, checked to be non-decreasing; records an error and returns empty if not.
std::optional<std::span<const double>> time_column(const CsvTable& table, std::string_view name,
                                                   std::vector<std::string>& errors) {
  try {
    const std::span<const double> time = table.column(name);
    if (const std::optional<std::size_t> row = first_unordered_time(time)) {
      errors.push_back(fmt::format("{}: time decreases (or is NaN) at data row {}", table.source(), *row + 1));
      return std::nullopt;
    }
    return time;
  } catch (const CsvError& e) {
    errors.emplace_back(e.what());
    return std::nullopt;
  }
}

std::optional<std::span<const double>> value_column(const CsvTable& table, std::string_view name,
                                                    std::vector<std::string>& errors) {
  try {
    return table.column(name);
  } catch (const CsvError& e) {
    errors.emplace_back(e.what());
    return std::nullopt;
  }
}

std::optional<double> information_difference(const CsvTable* information, const Quantity& q, double t,
                                             const Sample& reference) {
  if (information == nullptr) return std::nullopt;
  const auto time = information->find(kNescTime);
  const auto values = information->find(q.nesc);
  if (!time || !values || first_unordered_time(information->column(*time))) return std::nullopt;
  const std::optional<Sample> s = value_at(undo_float_stamps(information->column(*time)), information->column(*values), t);
  if (!s) return std::nullopt;
  return s->value - reference.value;
}

// max |ours - reference| over our samples inside the reference's time span, each stamp once.
RunMaximum run_maximum(const Quantity& q, std::span<const double> our_time, std::span<const double> ours,
                       std::span<const double> ref_time, std::span<const double> reference) {
  RunMaximum m{q.ours, 0.0, 0.0, 0};
  for (std::size_t i = 0; i < our_time.size(); ++i) {
    if (exact_row(our_time, our_time[i]) != i) continue;  // a repeated stamp: the first row counts
    const std::optional<Sample> r = value_at(ref_time, reference, our_time[i]);
    if (!r) continue;
    ++m.samples;
    const double d = std::abs(ours[i] - r->value);
    if (std::isnan(d) || d > m.max_abs_difference) {
      m.max_abs_difference = d;
      m.at_time_s = our_time[i];
    }
    if (std::isnan(d)) break;
  }
  return m;
}

}  // namespace

bool Comparison::passed() const {
  return errors.empty() && !checkpoints.empty() &&
         std::all_of(checkpoints.begin(), checkpoints.end(), [](const CheckpointDifference& d) { return d.passed(); });
}

Comparison compare(const NescCase& c, const CsvTable& ours, const CsvTable& reference, const CsvTable* information) {
  Comparison out;
  const auto our_time = time_column(ours, kOurTime, out.errors);
  const auto ref_stamps = time_column(reference, kNescTime, out.errors);
  if (!our_time || !ref_stamps) return out;
  const std::vector<double> ref_grid = undo_float_stamps(*ref_stamps);
  const std::span<const double> ref_time(ref_grid);
  out.reference_stamps_restored = !std::equal(ref_grid.begin(), ref_grid.end(), ref_stamps->begin());
  for (const Quantity& q : compared_quantities(c)) {
    const auto our_values = value_column(ours, q.ours, out.errors);
    const auto ref_values = value_column(reference, q.nesc, out.errors);
    if (!our_values || !ref_values) continue;
    for (const double t : kCheckpoints_s) {
      const std::optional<std::size_t> row = exact_row(*our_time, t);
      if (!row) {
        out.errors.push_back(fmt::format("{}: no row at TIME = {} s for {} (the deck prints every 0.1 s to 30 s)",
                                         ours.source(), t, q.ours));
        continue;
      }
      const std::optional<Sample> r = value_at(ref_time, *ref_values, t);
      if (!r) {
        out.errors.push_back(fmt::format("{}: no sample at t = {} s", reference.source(), t));
        continue;
      }
      const double mine = (*our_values)[*row];
      out.checkpoints.push_back({t, q.ours, mine, r->value, mine - r->value, q.tolerance,
                                 information_difference(information, q, t, *r)});
    }
    out.maxima.push_back(run_maximum(q, *our_time, *our_values, ref_time, *ref_values));
  }
  return out;
}

std::string format_comparison(const NescCase& c, const Comparison& comparison) {
  std::string s = fmt::format("NESC check-case {} ({}): OpenPOST vs SIM {:02d}; SIM {:02d} - SIM {:02d} for information\n",
                              c.number, c.title, kReferenceSim, kInformationSim, kReferenceSim);
  s += fmt::format("{:>5}  {:<11} {:>22} {:>22} {:>11} {:>9} {:>7} {:>11}\n", "t [s]", "quantity", "OpenPOST",
                   fmt::format("SIM {:02d}", kReferenceSim), "difference", "tolerance", "|d|/tol",
                   fmt::format("SIM {:02d} diff", kInformationSim));
  std::size_t within = 0;
  double last_time = -1.0;
  std::vector<CheckpointDifference> rows = comparison.checkpoints;
  std::stable_sort(rows.begin(), rows.end(),
                   [](const CheckpointDifference& a, const CheckpointDifference& b) { return a.time_s < b.time_s; });
  for (const CheckpointDifference& d : rows) {
    if (d.time_s != last_time && last_time >= 0.0) s += "\n";
    last_time = d.time_s;
    within += d.passed() ? 1U : 0U;
    const std::string info = d.information_difference ? fmt::format("{:+.3e}", *d.information_difference) : "-";
    s += fmt::format("{:>5g}  {:<11} {:>22.15g} {:>22.15g} {:>+11.3e} {:>9.1e} {:>6.0f}% {:>11}  {}\n", d.time_s,
                     d.quantity, d.ours, d.reference, d.difference, d.tolerance,
                     100.0 * std::abs(d.difference) / d.tolerance, info, d.passed() ? "ok" : "FAIL");
  }
  if (!comparison.maxima.empty()) {
    s += fmt::format("\nmax |OpenPOST - SIM {:02d}| over the common samples (information{}):\n", kReferenceSim,
                     comparison.reference_stamps_restored
                         ? fmt::format("; SIM {:02d}'s single-precision time stamps read as its exact 0.01-s grid", kReferenceSim)
                         : "");
    for (const RunMaximum& m : comparison.maxima)
      s += fmt::format("  {:<11} {:.3e} at t = {:g} s ({} samples)\n", m.quantity, m.max_abs_difference, m.at_time_s,
                       m.samples);
  }
  for (const std::string& e : comparison.errors) s += fmt::format("error: {}\n", e);
  s += fmt::format("result: {} ({} of {} checks within tolerance{})\n", comparison.passed() ? "PASS" : "FAIL", within,
                   comparison.checkpoints.size(),
                   comparison.errors.empty() ? "" : fmt::format(", {} error(s)", comparison.errors.size()));
  return s;
}

}  // namespace openpost::validation
