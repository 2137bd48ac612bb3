#pragma once
// The value of a sampled quantity at a given time. A stamp within kExactStamp_s of the time is
// taken as is (the first such row, so that of an event row and a print row at the same time the
// first written counts); otherwise the two neighbouring samples are interpolated linearly.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace openpost::validation {

inline constexpr double kExactStamp_s = 1e-9;

struct Sample {
  double value;
  bool interpolated;  // true when no stamp was within kExactStamp_s
};

// `time` must be non-decreasing (check_time_column). Empty when t is outside the samples.
[[nodiscard]] std::optional<Sample> value_at(std::span<const double> time, std::span<const double> values, double t);

// The index of the first row stamped within kExactStamp_s of t, if there is one.
[[nodiscard]] std::optional<std::size_t> exact_row(std::span<const double> time, double t);

// NESC SIM 05 samples every 0.01 s but writes each time stamp rounded to single precision
// (0.10000000149011612 for 0.1 s; up to 9.2e-7 s off at 16.04 s): its states belong to the exact
// grid, as SIM 04 - SIM 05 is smooth in time on the grid and jumps by 6e-4 ft every 0.4 s on the
// stamps as written. When every stamp equals the float rounding of front + k (back - front)/(n - 1),
// returns that grid; otherwise the stamps unchanged.
[[nodiscard]] std::vector<double> undo_float_stamps(std::span<const double> time);

// The row of the first decreasing (or NaN) time stamp, if there is one.
[[nodiscard]] std::optional<std::size_t> first_unordered_time(std::span<const double> time);

}  // namespace openpost::validation
