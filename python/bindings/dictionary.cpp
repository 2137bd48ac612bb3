#include "dictionary.hpp"

#include <string>

#include "openpost/core/units.hpp"
#include "openpost/core/variables.hpp"
#include "openpost/input/schema.hpp"

namespace openpost::python {
namespace py = pybind11;

py::list variable_rows() {
  py::list rows;
  for (const VariableInfo& v : all_variables()) {
    py::dict row;
    row["name"] = std::string(v.name);
    row["unit_metric"] = std::string(deck_unit(v.dimension, UnitSystem::metric).symbol);
    row["unit_english"] = std::string(deck_unit(v.dimension, UnitSystem::english).symbol);
    row["dimension"] = std::string(dimension_name(v.dimension));
    row["category"] = std::string(v.category);
    row["meaning"] = std::string(v.meaning);
    rows.append(row);
  }
  return rows;
}

py::list input_rows() {
  static constexpr const char* kTypes[] = {"real",          "integer",         "logical",         "choice",
                                           "variable",      "table_name",      "input_name",      "search_variable",
                                           "text",          "real_or_variable"};
  py::list rows;
  for (const input::InputSpec& s : input::all_inputs()) {
    py::dict row;
    row["name"] = std::string(s.name);
    row["group"] = std::string(input::group_label(s.group));
    row["type"] = kTypes[static_cast<std::size_t>(s.type)];
    row["unit_metric"] = std::string(deck_unit(s.dimension, UnitSystem::metric).symbol);
    row["unit_english"] = std::string(deck_unit(s.dimension, UnitSystem::english).symbol);
    row["elements"] = s.max_elements();
    row["default"] = std::string(s.default_value);
    py::list choices;
    for (std::string_view c : s.choices) choices.append(std::string(c));
    row["choices"] = choices;
    row["category"] = std::string(s.category);
    row["meaning"] = std::string(s.meaning);
    rows.append(row);
  }
  return rows;
}

}  // namespace openpost::python
