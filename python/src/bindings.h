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

#include <atomic>
#include <chrono>
#include <csignal>
#include <memory>
#include <mutex>
#include <string>

#include "glidetrack/io/json.h"
#include "glidetrack/io/param_schema.h"

namespace glidetrack::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_model(py::module_& m);
void bind_references(py::module_& m);
void bind_control(py::module_& m);
void bind_simulation(py::module_& m);
void bind_estimation(py::module_& m);
void bind_identification(py::module_& m);

/// "Name(field=value, ...)" of any bound object: every property of its class and bases, in the
/// order they were bound, by name and repr. A settings struct shows every field this way.
py::str fields_repr(const py::handle& self);

/// Gives the class the fields_repr() __repr__, unless it has one of its own. Done as the class
/// is bound, before any function takes an instance as a default, since pybind11 writes the
/// default's repr into that function's signature when it is bound.
template <typename Class>
Class& with_repr(Class& cls) {
  if (!cls.attr("__dict__").contains("__repr__")) cls.def("__repr__", [](const py::handle& self) { return fields_repr(self); });
  return cls;
}

/// Gives a value type __copy__ and __deepcopy__ (a C++ copy), so that copy.deepcopy of a Python
/// object holding one works (a Python controller's clone()), and its fields as its repr.
template <typename Class>
Class& copyable(Class& cls) {
  using T = typename Class::type;
  cls.def("__copy__", [](const T& v) { return T(v); });
  cls.def("__deepcopy__", [](const T& v, const py::dict&) { return T(v); }, py::arg("memo"));
  return with_repr(cls);
}

/// For the length of a long call from Python: SIGINT (Ctrl-C) asks the library's loops to stop
/// (util/interrupt.h), which they check before every control step, from any thread, with the
/// GIL released or not; the call then raises KeyboardInterrupt (bind_errors translates
/// Interrupted). Python's own handler is back once the call returns, and a SIGINT that came too
/// late for the loops to see is handed to it. Made with the GIL held; does nothing off the main
/// thread or when the program has a SIGINT handler of its own.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  struct sigaction previous_ {};
  bool installed_ = false;
};

/// A long call's optional `progress` callback, called progress(done, total): at most about ten
/// times a second of wall time, and always at done == total (each run's end). Callable from any
/// thread (a study's workers), with or without the GIL. None: does nothing.
class Progress {
 public:
  Progress(py::object callback, long total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  bool active() const { return active_; }
  long total() const { return total_; }
  /// `done` of total() are done (throttled unless done == total()).
  void report(long done);
  /// One more of total() is done.
  void step() { report(++done_); }
  /// Raises what the callback raised, if it did (it is not called again after that).
  void raise_if_failed();

 private:
  py::object callback_;
  std::unique_ptr<py::error_already_set> error_;
  bool active_;
  long total_;
  std::atomic<long> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_{};
};

namespace detail {

// The docstring of a setting: its meaning, unit, range, key and default.
inline std::string setting_doc(const ParamRow& row) {
  std::string d = row.meaning;
  d += " [" + (row.unit.empty() || row.unit == "1" ? std::string("-") : row.unit) + "]";
  if (row.kind == "block") return d + ". File key `" + row.key + "`, " + row.need + ".";
  d += row.kind == "choice" ? ". One of " + row.range : ". Range " + row.range;
  d += ". File key `" + row.key + "`, " + row.need + ", default " + row.value + ".";
  return d;
}

// Binds the members a schema declares as attributes of a Python class (see bind_params).
template <class Class, class S>
struct AttributeBinder : ParamVisitor<S> {
  Class& cls;
  const std::vector<ParamRow>& rows;

  AttributeBinder(Class& c, const std::vector<ParamRow>& r) : cls(c), rows(r) {}
  const ParamRow& row_of(const std::string& attribute) const {
    for (const ParamRow& r : rows)
      if (r.attribute == attribute) return r;
    throw std::logic_error("no schema row for attribute " + attribute);
  }
  template <class F>
  void field(const F& f) {
    if constexpr (F::kOwnMember) cls.def_readwrite(f.info.name, f.member, setting_doc(row_of(f.info.name)).c_str());
  }
  template <class E>
  void choice(const Choice<S, E>& c) {
    cls.def_readwrite(c.info.name, c.member, setting_doc(row_of(c.info.name)).c_str());
  }
  template <class Sub>
  void block(const Block<S, Sub>& b) {
    cls.def_readwrite(b.name, b.member, setting_doc(row_of(b.name)).c_str());
  }
};

// The value of every field of s and its blocks, by file key path.
template <class S>
struct ValueCollector : ParamVisitor<S> {
  const S& obj;
  std::string prefix;
  py::dict& out;

  ValueCollector(const S& o, std::string p, py::dict& d) : obj(o), prefix(std::move(p)), out(d) {}
  template <class F>
  void field(const F& f) {
    out[py::str(join_key_path(prefix, f.info.key))] = py::cast(f.of(obj));
  }
  template <class E>
  void choice(const Choice<S, E>& c) {
    out[py::str(join_key_path(prefix, c.info.key))] = py::str(c.name_of(obj.*c.member));
  }
  template <class Sub>
  void block(const Block<S, Sub>& b) {
    ValueCollector<Sub> sub(obj.*b.member, join_key_path(prefix, b.key), out);
    ParamSchema<Sub>::visit(sub);
  }
};

}  // namespace detail

/// Gives a settings struct S (one with a ParamSchema) its attributes, each documented with its
/// meaning, unit, range, file key and default, as the schema declares them, and
///   S.schema():   the schema's rows, [{key, attribute, kind, unit, range, need, default, meaning}];
///   s.by_key():   {file key path: value} of every field (vectors as arrays, choices by name).
/// Members the schema marks as no parameter (a preset's name, its actuator limits) are bound by
/// the caller.
template <class Class>
Class& bind_params(Class& cls) {
  using S = typename Class::type;
  with_repr(cls);
  const std::vector<ParamRow> rows = param_rows<S>();
  detail::AttributeBinder<Class, S> binder(cls, rows);
  ParamSchema<S>::visit(binder);
  cls.def_static(
      "schema",
      []() {
        py::list out;
        for (const ParamRow& r : param_rows<S>()) {
          py::dict d;
          d["key"] = r.key;
          d["attribute"] = r.attribute;
          d["kind"] = r.kind;
          d["unit"] = r.unit;
          d["range"] = r.range;
          d["need"] = r.need;
          d["default"] = r.value;
          d["meaning"] = r.meaning;
          out.append(d);
        }
        return out;
      },
      "Every setting as its schema declares it: key, attribute, kind, unit, range, need, default, meaning.");
  cls.def(
      "by_key",
      [](const S& s) {
        py::dict out;
        detail::ValueCollector<S> c(s, "", out);
        ParamSchema<S>::visit(c);
        return out;
      },
      "{file key path: value} of every setting.");
  return cls;
}

/// Adds `note` to the Python exception `e` (BaseException.add_note, Python 3.11), so that the
/// traceback shows it; older Pythons keep the exception as it is.
void add_note(py::error_already_set& e, const std::string& note);

/// "in <what> at t = <t> s of simulated time": the note a Python callback's exception gets
/// when a run called it.
std::string simulated_time_note(const std::string& what, double t);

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
