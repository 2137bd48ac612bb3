#pragma once
// samples.csv of a Monte Carlo run (docs/montecarlo.md): one row per sample, in sample order:
// SAMPLE, STATUS, each dispersed input as flown and each output, headed NAME@EVENT[unit] in the
// deck's units (an output at the trajectory's end: NAME[unit]), then REASON, why the trajectory
// ended (quoted). An output a sample did not reach is empty. While the run goes, the rows are
// appended in the order the samples finish to a journal (`--resume` reads it back).

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace openpost::output {

struct SampleRow {
  std::size_t sample = 0;
  std::string status;            // done, not_converged, aborted, failed
  std::vector<double> inputs;    // the dispersed inputs as flown, deck units
  std::vector<double> outputs;   // deck units; NaN: not reached
  std::string reason;
};

[[nodiscard]] std::string samples_csv_header(std::span<const std::string> input_headers,
                                             std::span<const std::string> output_headers);
[[nodiscard]] std::string samples_csv_line(const SampleRow& row);
// A line as samples_csv_line writes it, with `inputs` and `outputs` values; none if it is not one
// (a line a killed run cut short).
[[nodiscard]] std::optional<SampleRow> parse_samples_csv_line(std::string_view line, std::size_t inputs,
                                                              std::size_t outputs);

}  // namespace openpost::output
