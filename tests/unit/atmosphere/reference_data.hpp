#pragma once
// Reference CSVs from ../shared/reference (STYLE.md P11). The directory comes from CMake
// (OPENPOST_REFERENCE_DIR); a missing file fails the test when OPENPOST_REQUIRE_REFDATA is on
// (CI) and otherwise skips it with a loud message naming the path.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace openpost::atmosphere::test {

// The relative difference of a computed value from a reference one.
inline double relative(double actual, double expected) { return actual / expected - 1.0; }

class ReferenceCsv {
 public:
  ReferenceCsv(std::string path, std::vector<std::string> header, std::vector<std::vector<std::string>> rows);

  [[nodiscard]] std::size_t size() const { return rows_.size(); }
  // The cell of `column` in row `row` as a number; nullopt if it is empty or not purely numeric
  // (e.g. "188.893 (=T_M)", a note rather than a value of the column).
  [[nodiscard]] std::optional<double> number(std::size_t row, std::string_view column) const;
  // Half a unit in the last digit printed in that cell, relative to its value: the rounding of a
  // published figure ("3.210e-5" -> 0.0005e-5 / 3.210e-5 = 1.6e-4).
  [[nodiscard]] double rounding(std::size_t row, std::string_view column) const;
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;

  [[nodiscard]] const std::string* cell(std::size_t row, std::string_view column) const;
};

// Reads `file_name` from the reference directory into `out`; on a missing file it FAILs or
// SKIPs the calling test (so the caller returns when `out` is empty).
void read_reference_csv(const std::string& file_name, std::optional<ReferenceCsv>& out);

}  // namespace openpost::atmosphere::test
