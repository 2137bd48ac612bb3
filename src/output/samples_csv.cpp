#include "openpost/output/samples_csv.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <charconv>
#include <iterator>
#include <cmath>
#include <limits>

namespace openpost::output {

namespace {

// The shortest text that reads back to the same double; empty for NaN.
std::string number_text(double value) { return std::isnan(value) ? std::string() : fmt::format("{}", value); }

std::string csv_quoted(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

}  // namespace

std::string samples_csv_header(std::span<const std::string> input_headers, std::span<const std::string> output_headers) {
  return fmt::format("SAMPLE,STATUS,{}{}{}REASON\n", fmt::join(input_headers, ","), input_headers.empty() ? "" : ",",
                     fmt::format("{}{}", fmt::join(output_headers, ","), output_headers.empty() ? "" : ","));
}

std::string samples_csv_line(const SampleRow& row) {
  auto line = fmt::memory_buffer();
  fmt::format_to(std::back_inserter(line), "{},{}", row.sample, row.status);
  for (double v : row.inputs) fmt::format_to(std::back_inserter(line), ",{}", number_text(v));
  for (double v : row.outputs) fmt::format_to(std::back_inserter(line), ",{}", number_text(v));
  fmt::format_to(std::back_inserter(line), ",{}\n", csv_quoted(row.reason));
  return fmt::to_string(line);
}

std::optional<SampleRow> parse_samples_csv_line(std::string_view line, std::size_t inputs, std::size_t outputs) {
  // The fields before REASON hold no comma or quote; REASON is quoted, with "" for a quote.
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (fields.size() < 2 + inputs + outputs) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) return std::nullopt;
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
  std::string_view rest = line.substr(start);
  if (rest.size() < 2 || rest.front() != '"' || rest.back() != '"') return std::nullopt;
  SampleRow row;
  for (std::size_t k = 1; k + 1 < rest.size(); ++k) {
    if (rest[k] == '"') ++k;  // "" stands for one quote
    row.reason += rest[k];
  }
  const auto number = [](std::string_view text) -> std::optional<double> {
    if (text.empty()) return std::numeric_limits<double>::quiet_NaN();
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
  };
  const auto [end, error] = std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), row.sample);
  if (error != std::errc() || end != fields[0].data() + fields[0].size() || fields[1].empty()) return std::nullopt;
  row.status = std::string(fields[1]);
  for (std::size_t k = 0; k < inputs + outputs; ++k) {
    const std::optional<double> value = number(fields[2 + k]);
    if (!value) return std::nullopt;
    (k < inputs ? row.inputs : row.outputs).push_back(*value);
  }
  return row;
}

}  // namespace openpost::output
