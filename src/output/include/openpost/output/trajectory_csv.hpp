#pragma once
// trajectory.csv (DECK.md section 5, binding): one row per print time and per event of the final
// trajectory; the print-list variables in their order, headed NAME[unit] in the deck's units,
// then an EVENT column holding the event number on event rows and empty elsewhere. Rows are
// written as the trajectory is flown; the file appears only when commit() succeeds.

#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "openpost/core/units.hpp"
#include "openpost/core/variables.hpp"
#include "openpost/output/atomic_file.hpp"
#include "openpost/output/columns.hpp"

namespace openpost::output {

class TrajectoryCsv {
 public:
  TrajectoryCsv(const std::filesystem::path& path, std::vector<Column> columns, UnitSystem units);

  // One row: `values_si[i]` is the value of column i in SI; `event` is set on event rows.
  void add_row(std::span<const double> values_si, std::optional<double> event);

  void commit() { file_.commit(); }
  [[nodiscard]] std::size_t rows() const { return rows_; }

 private:
  AtomicFile file_;
  std::vector<Column> columns_;
  UnitSystem units_;
  std::size_t rows_ = 0;
  std::string line_;  // reused for each row
};

}  // namespace openpost::output
