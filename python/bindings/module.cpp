// openpost._openpost: the compiled core of the Python package (python/openpost/deck.py wraps it;
// docs/python.md). Every run releases the GIL while it flies.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "deck_session.hpp"
#include "dictionary.hpp"
#include "openpost/core/variables.hpp"

namespace py = pybind11;
using openpost::app::DeckSession;

namespace {

py::object to_python(const std::optional<openpost::input::Scalar>& value) {
  if (!value) return py::none();
  return std::visit(
      [](const auto& v) -> py::object {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, openpost::VariableId>)
          return py::str(std::string(openpost::variable_info(v).name));
        else
          return py::cast(v);
      },
      *value);
}

// Text that may hold a deck's bytes that are not UTF-8 (a message quoting them): replaced, not an error.
py::str text_of(const std::string& text) {
  PyObject* decoded = PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "replace");
  if (!decoded) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(decoded);
}

py::list diagnostics_of(const openpost::Diagnostics& diagnostics) {
  py::list out;
  for (const openpost::Diagnostic& d : diagnostics.items()) {
    py::dict row;
    row["severity"] = d.severity == openpost::Severity::error ? "error" : "warning";
    row["id"] = text_of(d.id);
    row["file"] = text_of(d.loc.file);
    row["line"] = d.loc.line;
    row["column"] = d.loc.column;
    row["where"] = text_of(d.key_path);
    row["message"] = text_of(d.message);
    row["expected"] = text_of(d.expected);
    row["hint"] = text_of(d.suggestion);
    row["text"] = text_of(openpost::format_diagnostic(d));
    out.append(row);
  }
  return out;
}

// The rows as a NumPy array that owns them (no copy).
py::dict trajectory_dict(openpost::app::TrajectoryRows&& rows) {
  const std::size_t columns = rows.headers.size();
  auto values = std::make_unique<std::vector<double>>(std::move(rows.values));
  const std::size_t count = columns == 0 ? 0 : values->size() / columns;
  double* data = values->data();
  py::capsule owner(values.release(), [](void* p) { delete static_cast<std::vector<double>*>(p); });
  py::dict out;
  out["headers"] = rows.headers;
  out["rows"] = py::array_t<double>({count, columns}, {columns * sizeof(double), sizeof(double)}, data, owner);
  out["summary_json"] = rows.summary_json;
  return out;
}

}  // namespace

PYBIND11_MODULE(_openpost, module) {
  module.doc() = "OpenPOST's compiled core (use the package openpost: docs/python.md)";
  py::class_<DeckSession>(module, "DeckHandle")
      .def(py::init([](const py::bytes& text, std::string name) { return DeckSession(std::string(text), std::move(name)); }),
           py::arg("text"), py::arg("name"))
      .def_property_readonly("text", [](const DeckSession& h) { return py::bytes(h.text()); })
      .def_property_readonly("name", &DeckSession::name)
      .def_property_readonly("overrides", &DeckSession::overrides)
      .def_property_readonly("ok", &DeckSession::ok)
      .def("diagnostics", [](const DeckSession& h) { return diagnostics_of(h.diagnostics()); })
      .def("set_overrides",
           [](DeckSession& h, std::vector<std::string> overrides) { return diagnostics_of(h.set_overrides(std::move(overrides))); })
      .def("get",
           [](const DeckSession& h, const std::string& name, double event) {
             py::list out;
             for (const auto& element : h.get(name, event)) out.append(to_python(element));
             return out;
           })
      .def("is_array", &DeckSession::is_array)
      .def("fly",
           [](const DeckSession& h) {
             openpost::app::TrajectoryRows rows;
             {
               py::gil_scoped_release free;
               rows = h.fly();
             }
             return trajectory_dict(std::move(rows));
           })
      .def("run_into", &DeckSession::run_into, py::arg("folder"), py::arg("search"), py::arg("threads"),
           py::call_guard<py::gil_scoped_release>())
      .def("monte_share", &DeckSession::monte_share, py::arg("rank"), py::arg("ranks"), py::arg("threads"),
           py::call_guard<py::gil_scoped_release>())
      .def(
          "monte_finish",
          [](const DeckSession& h, const std::vector<std::string>& lines, const std::optional<std::string>& folder) {
            openpost::app::MonteTexts texts;
            {
              py::gil_scoped_release free;
              texts = h.monte_finish(lines, folder);
            }
            py::dict out;
            out["samples_csv"] = texts.samples_csv;
            out["statistics_json"] = texts.statistics_json;
            out["summary_json"] = texts.summary_json;
            return out;
          },
          py::arg("lines"), py::arg("folder"));
  module.def("variables", &openpost::python::variable_rows);
  module.def("inputs", &openpost::python::input_rows);
}
