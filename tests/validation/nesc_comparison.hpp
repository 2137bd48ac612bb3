#pragma once
// OpenPOST's trajectory.csv against one NESC check-case: the differences from SIM 05 at each
// checkpoint, judged against the case's tolerances, with SIM 04 - SIM 05 beside them for
// information, and the largest difference over all common samples.

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "csv_table.hpp"
#include "nesc_cases.hpp"

namespace openpost::validation {

inline constexpr std::string_view kOurTime = "TIME[s]";
inline constexpr std::string_view kNescTime = "time";

struct CheckpointDifference {
  double time_s;
  std::string_view quantity;  // our column name
  double ours;
  double reference;   // SIM 05
  double difference;  // ours - reference
  double tolerance;
  std::optional<double> information_difference;  // SIM 04 - SIM 05

  [[nodiscard]] bool passed() const { return std::abs(difference) <= tolerance; }  // NaN fails
};

struct RunMaximum {
  std::string_view quantity;
  double max_abs_difference;  // NaN if any sample was NaN
  double at_time_s;
  std::size_t samples;
};

struct Comparison {
  std::vector<CheckpointDifference> checkpoints;
  std::vector<RunMaximum> maxima;
  std::vector<std::string> errors;  // what kept a comparison from being made
  bool reference_stamps_restored = false;  // SIM 05's float stamps replaced by its grid (undo_float_stamps)

  [[nodiscard]] bool passed() const;
};

// `ours` has the column kOurTime and each Quantity::ours column; `reference` and `information`
// are NESC files (kNescTime and Quantity::nesc columns). `information` may be null. Our file must
// hold a row stamped at each checkpoint. The NESC files are read at their times as restored by
// undo_float_stamps, interpolated where they have no stamp within kExactStamp_s.
[[nodiscard]] Comparison compare(const NescCase& c, const CsvTable& ours, const CsvTable& reference,
                                 const CsvTable* information);

// The report a developer reads: a table per checkpoint, the run maxima and the verdict.
[[nodiscard]] std::string format_comparison(const NescCase& c, const Comparison& comparison);

}  // namespace openpost::validation
