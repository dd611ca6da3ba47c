// SPDX-License-Identifier: BSD-3-Clause
// The module, its exceptions and the helpers every area uses.
#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>

#include "bindings.h"
#include "glidetrack/identification/flight_log.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/shipped_configs.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/interrupt.h"
#include "glidetrack/version.h"

namespace glidetrack::python {

namespace fs = std::filesystem;

namespace {

std::string& data_dir_slot() {
  static std::string dir;
  return dir;
}

// Raises `type` with message `what` and the given attributes set on the exception object.
void raise_with(PyObject* type, const char* what, const py::dict& attributes) {
  py::object error = py::reinterpret_borrow<py::object>(type)(py::str(what));
  for (auto item : attributes) py::setattr(error, item.first, item.second);
  PyErr_SetObject(type, error.ptr());
}

void on_sigint(int sig) { g_interrupt_signal.store(sig); }

// Every bound class of the module gets the fields repr if it has no repr of its own.
void give_every_class_a_repr(py::module_& m) {
  for (auto item : m.attr("__dict__").cast<py::dict>()) {
    py::handle v = item.second;
    if (!PyType_Check(v.ptr()) || py::hasattr(v, "__members__")) continue;  // enums have theirs
    if (!py::detail::get_type_info(reinterpret_cast<PyTypeObject*>(v.ptr()))) continue;  // exceptions
    if (v.attr("__dict__").contains("__repr__")) continue;
    py::setattr(v, "__repr__", py::cpp_function([](const py::handle& self) { return fields_repr(self); },
                                                py::name("__repr__"), py::is_method(v)));
  }
}

}  // namespace

py::str fields_repr(const py::handle& self) {
  const py::handle property = reinterpret_cast<PyObject*>(&PyProperty_Type);
  const py::tuple mro = py::type::handle_of(self).attr("__mro__");
  std::vector<std::string> names;
  for (std::size_t i = mro.size(); i-- > 0;) {
    for (auto item : mro[i].attr("__dict__").cast<py::dict>()) {
      const std::string name = py::str(item.first);
      if (name.empty() || name[0] == '_' || !py::isinstance(item.second, property)) continue;
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  std::string fields;
  for (const std::string& name : names) {
    py::object value;
    try {
      value = self.attr(name.c_str());
    } catch (py::error_already_set&) {
      continue;  // a property that cannot be read now is left out
    }
    // Arrays as lists: one line, every digit.
    if (py::hasattr(value, "tolist") && py::hasattr(value, "shape")) value = value.attr("tolist")();
    fields += (fields.empty() ? "" : ", ") + name + "=" + std::string(py::repr(value));
  }
  return py::str(std::string(py::str(py::type::handle_of(self).attr("__name__"))) + "(" + fields + ")");
}

void add_note(py::error_already_set& e, const std::string& note) {
  const py::object value = e.value();
  if (py::hasattr(value, "add_note")) value.attr("add_note")(note);
}

std::string simulated_time_note(const std::string& what, double t) {
  return "in " + what + " at t = " + shortest_decimal(t) + " s of simulated time";
}

InterruptScope::InterruptScope() {
  // Only where Ctrl-C would raise KeyboardInterrupt anyway: on the main thread, with Python's
  // default handler (not one of the program's own, nor SIG_IGN).
  const py::module_ threading = py::module_::import("threading");
  const py::module_ signal = py::module_::import("signal");
  if (!threading.attr("current_thread")().is(threading.attr("main_thread")()) ||
      !signal.attr("getsignal")(SIGINT).is(signal.attr("default_int_handler")))
    return;
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  installed_ = sigaction(SIGINT, &action, &previous_) == 0;
}

InterruptScope::~InterruptScope() {
  if (!installed_) return;
  sigaction(SIGINT, &previous_, nullptr);
  // A stop the loops did not see (it came after their last check) is Python's to handle.
  if (g_interrupt_signal.exchange(0) != 0 && !std::uncaught_exceptions()) PyErr_SetInterrupt();
}

Progress::Progress(py::object callback, long total)
    : callback_(std::move(callback)), active_(!callback_.is_none()), total_(total) {}

Progress::~Progress() {
  py::gil_scoped_acquire gil;
  callback_ = py::object();
  error_.reset();
}

void Progress::report(long done) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!active_ || (done < total_ && now - last_ < std::chrono::milliseconds(100))) return;
  last_ = now;
  py::gil_scoped_acquire gil;
  try {
    callback_(done, total_);
  } catch (py::error_already_set& e) {
    active_ = false;
    error_ = std::make_unique<py::error_already_set>(std::move(e));
  }
}

void Progress::raise_if_failed() {
  if (error_) {
    py::error_already_set e = std::move(*error_);
    error_.reset();
    throw e;
  }
}

std::string resolve_config(const std::string& arg, const std::string& kind) {
  try {
    return glidetrack::resolve_config(arg, kind, [] { return fs::path(data_dir_slot()); });
  } catch (const ConfigNotFound& e) {
    PyErr_SetString(PyExc_FileNotFoundError, e.what());
    throw py::error_already_set();
  }
}

py::object to_python(const Json& j) {
  switch (j.type()) {
    case Json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_python(it.value());
      return std::move(d);
    }
    case Json::value_t::array: {
      py::list l;
      for (const Json& e : j) l.append(to_python(e));
      return std::move(l);
    }
    case Json::value_t::string:
      return py::str(j.get<std::string>());
    case Json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case Json::value_t::number_integer:
      return py::int_(j.get<long long>());
    case Json::value_t::number_unsigned:
      return py::int_(j.get<unsigned long long>());
    case Json::value_t::number_float: {
      const double v = j.get<double>();
      if (!std::isfinite(v)) return py::none();  // as written to a JSON file
      return py::float_(v);
    }
    default:
      return py::none();
  }
}

py::dict columns_dict(const std::vector<std::string>& names, const std::vector<double>& rows) {
  const std::size_t nc = names.size();
  const std::size_t nr = nc == 0 ? 0 : rows.size() / nc;
  py::array_t<double> table({static_cast<py::ssize_t>(nc), static_cast<py::ssize_t>(nr)});
  auto t = table.mutable_unchecked<2>();
  for (std::size_t r = 0; r < nr; ++r)
    for (std::size_t c = 0; c < nc; ++c)
      t(static_cast<py::ssize_t>(c), static_cast<py::ssize_t>(r)) = rows[r * nc + c];
  py::dict out;
  for (std::size_t c = 0; c < nc; ++c) out[py::str(names[c])] = table[py::int_(c)];
  return out;
}

void bind_errors(py::module_& m) {
  // ConfigError: bad input in a file (the CLI's exit code 2), with the file, line and key path
  // of the offending node. CsvError adds the column. DataError: a log or table that cannot be used.
  static py::exception<ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  static py::exception<CsvError> csv_error(m, "CsvError", config_error.ptr());
  static py::exception<DataError> data_error(m, "DataError", PyExc_ValueError);
  static py::exception<LogWriteError> log_write_error(m, "LogWriteError", PyExc_OSError);
  config_error.doc() =
      "Bad input in a configuration file: str() is the CLI's message 'file:line: key.path: expected ..., got ...'; "
      "attributes file, line, key_path, expectation.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const CsvError& e) {
      py::dict a;
      a["file"] = e.file();
      a["line"] = e.line();
      a["key_path"] = e.key_path();
      a["expectation"] = e.expectation();
      a["column"] = e.column();
      raise_with(csv_error.ptr(), e.what(), a);
    } catch (const ConfigError& e) {
      py::dict a;
      a["file"] = e.file();
      a["line"] = e.line();
      a["key_path"] = e.key_path();
      a["expectation"] = e.expectation();
      raise_with(config_error.ptr(), e.what(), a);
    } catch (const DataError& e) {
      PyErr_SetString(data_error.ptr(), e.what());
    } catch (const LogWriteError& e) {
      PyErr_SetString(log_write_error.ptr(), e.what());
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
}

}  // namespace glidetrack::python

PYBIND11_MODULE(_glidetrack, m) {
  namespace py = pybind11;
  namespace gp = glidetrack::python;
  m.doc() = "glidetrack: trajectory tracking for underwater gliding robots (C++17 library)";
  // Classes, functions and exceptions are glidetrack.X (the package re-exports them), also in
  // the signatures pybind11 writes as each function is bound.
  const py::object module_name = m.attr("__name__");
  m.attr("__name__") = "glidetrack";
  m.attr("__version__") = GLIDETRACK_VERSION_STRING;
  m.def("_set_data_dir", [](const std::string& dir) { gp::data_dir_slot() = dir; },
        "Sets the folder holding config/ (share/glidetrack); done by __init__.py.");
  m.def("data_dir", [] { return gp::data_dir_slot(); }, "The folder holding the shipped config/ files.");
  m.def("resolve_config", &gp::resolve_config, py::arg("arg"), py::arg("kind"),
        "An existing file as given, or config/<kind>/<name>.yaml of the data folder for a bare name "
        "(kind: studies, scenarios, vehicles, controllers, sensors, identification, ...).");
  gp::bind_errors(m);
  gp::bind_model(m);
  gp::bind_references(m);
  gp::bind_control(m);
  gp::bind_simulation(m);
  gp::bind_estimation(m);
  gp::bind_identification(m);
  gp::give_every_class_a_repr(m);
  m.attr("__name__") = module_name;
}
