#pragma once
// The variable dictionary and the input catalog as Python lists of dicts (openpost.variables(),
// openpost.inputs()).

#include <pybind11/pybind11.h>

namespace openpost::python {

[[nodiscard]] pybind11::list variable_rows();
[[nodiscard]] pybind11::list input_rows();

}  // namespace openpost::python
