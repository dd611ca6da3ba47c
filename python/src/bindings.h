// SPDX-License-Identifier: BSD-3-Clause
// The Python module `glidetrack` (python/glidetrack/__init__.py re-exports _glidetrack).
// One bind_* function per library area; each source file binds one area.
//
// Ownership: references and controllers are held by std::shared_ptr, so an object made in
// C++ (a preset, a reference read from YAML) and one subclassed in Python are passed alike.
// Objects that keep a C++ reference to another (a backstepping controller to its model) keep
// that Python object alive (py::keep_alive).
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "glidetrack/io/json.h"

namespace glidetrack::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_model(py::module_& m);
void bind_references(py::module_& m);
void bind_control(py::module_& m);
void bind_simulation(py::module_& m);
void bind_estimation(py::module_& m);
void bind_identification(py::module_& m);

/// Gives a value type __copy__ and __deepcopy__ (a C++ copy), so that copy.deepcopy of a Python
/// object holding one works (a Python controller's clone()).
template <typename Class>
Class& copyable(Class& cls) {
  using T = typename Class::type;
  cls.def("__copy__", [](const T& v) { return T(v); });
  cls.def("__deepcopy__", [](const T& v, const py::dict&) { return T(v); }, py::arg("memo"));
  return cls;
}

/// A config argument: an existing file as given, else a bare name of a shipped config of
/// `kind` (config/<kind>/<name>.yaml in the data folder, see __init__.py), by the library's
/// resolve_config (io/shipped_configs.h) as on the command line. FileNotFoundError with the
/// command line's message otherwise: the argument, the closest shipped name and the shipped ones.
std::string resolve_config(const std::string& arg, const std::string& kind);

/// A JSON document as Python objects (dict, list, float, int, str, bool, None).
py::object to_python(const Json& j);

/// {name: column} of a row-major table: one 1-D float64 array per column.
py::dict columns_dict(const std::vector<std::string>& names, const std::vector<double>& rows);

}  // namespace glidetrack::python
