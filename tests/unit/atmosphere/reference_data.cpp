#include "reference_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include <gtest/gtest.h>

namespace openpost::atmosphere::test {

namespace {

std::vector<std::string> split(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

ReferenceCsv::ReferenceCsv(std::string path, std::vector<std::string> header, std::vector<std::vector<std::string>> rows)
    : path_(std::move(path)), header_(std::move(header)), rows_(std::move(rows)) {}

const std::string* ReferenceCsv::cell(std::size_t row, std::string_view column) const {
  const auto found = std::find(header_.begin(), header_.end(), column);
  if (found == header_.end()) {
    ADD_FAILURE() << path_ << " has no column '" << column << "'";
    return nullptr;
  }
  const auto index = static_cast<std::size_t>(found - header_.begin());
  return index < rows_.at(row).size() ? &rows_[row][index] : nullptr;
}

double ReferenceCsv::rounding(std::size_t row, std::string_view column) const {
  const auto value = number(row, column);
  if (!value || *value == 0.0) return 0.0;
  const std::string& text = *cell(row, column);
  const std::size_t e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const std::size_t point = mantissa.find('.');
  const int decimals = point == std::string::npos ? 0 : static_cast<int>(mantissa.size() - point - 1);
  const int exponent = e == std::string::npos ? 0 : std::stoi(text.substr(e + 1));
  return 0.5 * std::pow(10.0, exponent - decimals) / std::abs(*value);
}

std::optional<double> ReferenceCsv::number(std::size_t row, std::string_view column) const {
  const std::string* found = cell(row, column);
  if (found == nullptr) return std::nullopt;
  const std::string& cell = *found;
  double value = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (cell.empty() || error != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return value;
}

void read_reference_csv(const std::string& file_name, std::optional<ReferenceCsv>& out) {
  const std::filesystem::path path = std::filesystem::path(OPENPOST_REFERENCE_DIR) / file_name;
  std::ifstream file(path);
  if (!file) {
    if (OPENPOST_REQUIRE_REFDATA) {
      FAIL() << "REFERENCE DATA MISSING: " << path.string()
             << " (set OPENPOST_REFERENCE_DIR to the folder holding the shared reference CSVs)";
    }
    GTEST_SKIP() << "REFERENCE DATA MISSING, TEST SKIPPED: " << path.string()
                 << " (set OPENPOST_REFERENCE_DIR; CI sets OPENPOST_REQUIRE_REFDATA=ON and fails instead)";
  }
  std::string line;
  std::getline(file, line);
  std::vector<std::string> header = split(line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(file, line)) {
    if (!line.empty()) rows.push_back(split(line));
  }
  out.emplace(path.string(), std::move(header), std::move(rows));
}

}  // namespace openpost::atmosphere::test
