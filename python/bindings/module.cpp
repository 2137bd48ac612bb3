// openpost._openpost: the compiled core of the Python package (docs/python.md).

#include <pybind11/pybind11.h>

PYBIND11_MODULE(_openpost, module) { module.doc() = "OpenPOST's compiled core (use the package openpost)"; }
