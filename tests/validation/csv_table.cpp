#include "csv_table.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <limits>
#include <utility>

namespace openpost::validation {

namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

std::optional<double> parse_number(std::string_view cell) {
  if (cell.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (cell.front() == '+') cell.remove_prefix(1);  // from_chars takes no '+'
  double value = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (error != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return value;
}

}  // namespace

CsvTable::CsvTable(std::string source, std::vector<std::string> names, std::vector<std::vector<double>> columns)
    : source_(std::move(source)), names_(std::move(names)), columns_(std::move(columns)) {
  if (names_.size() != columns_.size())
    throw CsvError(fmt::format("{}: {} names for {} columns", source_, names_.size(), columns_.size()));
  rows_ = columns_.empty() ? 0 : columns_.front().size();
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i].size() != rows_)
      throw CsvError(fmt::format("{}: column '{}' has {} rows, expected {}", source_, names_[i], columns_[i].size(), rows_));
}

CsvTable CsvTable::read(std::istream& in, std::string source) {
  std::string line;
  std::size_t line_number = 0;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    const std::vector<std::string_view> cells = split(line);
    if (names.empty()) {
      names.assign(cells.begin(), cells.end());
      columns.resize(names.size());
      continue;
    }
    if (cells.size() != names.size())
      throw CsvError(fmt::format("{}:{}: {} cells, the header has {}", source, line_number, cells.size(), names.size()));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::optional<double> value = parse_number(cells[i]);
      if (!value)
        throw CsvError(fmt::format("{}:{}: column {} ('{}'): '{}' is not a number", source, line_number, i + 1, names[i], cells[i]));
      columns[i].push_back(*value);
    }
  }
  if (names.empty()) throw CsvError(fmt::format("{}: no header row", source));
  return CsvTable(std::move(source), std::move(names), std::move(columns));
}

CsvTable CsvTable::read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw CsvError(fmt::format("{}: cannot open the file", path.string()));
  return read(in, path.string());
}

std::optional<std::size_t> CsvTable::find(std::string_view name) const {
  const auto found = std::find(names_.begin(), names_.end(), name);
  if (found == names_.end()) return std::nullopt;
  return static_cast<std::size_t>(found - names_.begin());
}

std::span<const double> CsvTable::column(std::string_view name) const {
  if (const std::optional<std::size_t> index = find(name)) return column(*index);
  throw CsvError(fmt::format("{}: no column '{}' (columns: {})", source_, name, fmt::join(names_, ", ")));
}

}  // namespace openpost::validation
