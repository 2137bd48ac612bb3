#include "openpost/output/trajectory_csv.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "openpost/output/columns.hpp"

namespace openpost::output {

TrajectoryCsv::TrajectoryCsv(const std::filesystem::path& path, std::vector<Column> columns, UnitSystem units)
    : file_(path), columns_(std::move(columns)), units_(units) {
  std::string header;
  for (const Column& c : columns_) header += column_name(c, units_) + ",";
  header += "EVENT\n";
  file_.write(header);
}

void TrajectoryCsv::add_row(std::span<const double> values_si, std::optional<double> event) {
  if (values_si.size() != columns_.size())
    throw std::logic_error(fmt::format("trajectory row has {} values for {} columns", values_si.size(), columns_.size()));
  line_.clear();
  for (std::size_t i = 0; i < columns_.size(); ++i)
    line_ += format_value(values_si[i], columns_[i].dimension, units_) + ",";
  if (event) line_ += fmt::format("{}", *event);
  line_ += "\n";
  file_.write(line_);
  ++rows_;
}

}  // namespace openpost::output
