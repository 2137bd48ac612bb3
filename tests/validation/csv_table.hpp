#pragma once
// A numeric CSV file read whole: one header row of column names, then rows of numbers. Serves
// both OpenPOST's trajectory.csv (`NAME[unit]` columns, an `EVENT` column empty on print rows)
// and the NESC check-case files (SIM 05's last column repeats `feVelocity_ft_s_Z`; a name
// that appears twice refers to its first column).

#include <cstddef>
#include <filesystem>
#include <istream>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace openpost::validation {

// A file that is not a numeric CSV; the message names the source, line and column.
class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CsvTable {
 public:
  // Columns of equal length, in header order. Throws CsvError on unequal lengths.
  CsvTable(std::string source, std::vector<std::string> names, std::vector<std::vector<double>> columns);

  // Reads `in`: a cell is a number (std::from_chars: "1.5E3", "nan", "-0.0") or empty (NaN);
  // anything else, a row of the wrong length or no header throws CsvError. Blank lines and a
  // trailing '\r' (CRLF files) are ignored. `source` names the input in messages.
  [[nodiscard]] static CsvTable read(std::istream& in, std::string source);
  [[nodiscard]] static CsvTable read_file(const std::filesystem::path& path);

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  [[nodiscard]] std::size_t rows() const { return rows_; }
  // The index of the first column called `name`, if any.
  [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const;
  [[nodiscard]] std::span<const double> column(std::size_t index) const { return columns_.at(index); }
  // The first column called `name`; throws CsvError naming the file's columns if there is none.
  [[nodiscard]] std::span<const double> column(std::string_view name) const;

 private:
  std::string source_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  std::size_t rows_ = 0;
};

}  // namespace openpost::validation
