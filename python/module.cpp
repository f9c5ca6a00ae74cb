// `_sentinel`, the compiled half of the Python module (docs/python.md): the exceptions, the
// conversions every binding shares, and the module itself. `sentinel.py` is the half users
// import.
#include <cmath>
#include <limits>

#include "bindings.hpp"
#include "sentinel/finite.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/result_reader.hpp"

namespace sentinel::python {

py::object to_python(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

std::string json_text(const py::handle& value, const std::string& field, bool allow_nan) {
  // NumPy arrays and scalars become lists and numbers, paths their text.
  const py::cpp_function plain([](const py::handle& object) -> py::object {
    if (py::hasattr(object, "tolist")) return object.attr("tolist")();
    if (py::hasattr(object, "__fspath__")) return py::module_::import("os").attr("fspath")(object);
    throw py::type_error("not JSON");
  });
  try {
    return py::module_::import("json")
        .attr("dumps")(value, py::arg("default") = plain, py::arg("allow_nan") = allow_nan)
        .cast<std::string>();
  } catch (const py::error_already_set&) {
    throw InputError(field, std::string(py::repr(value)).substr(0, 80), kJsonRule);
  }
}

nlohmann::json to_json(const py::handle& value, const std::string& field) {
  // NaN and infinities are refused, as no field of Sentinel's JSON holds one.
  const std::string text = json_text(value, field, false);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {  // an int beyond a double's range: 10**400
    throw InputError(field, std::string(py::repr(value)).substr(0, 80), kJsonRule);
  }
}

py::str decoded(const std::string& text) {
  // Messages may quote the bytes of a file that is not UTF-8: shown escaped, never an error.
  return py::reinterpret_steal<py::str>(
      PyUnicode_DecodeUTF8(text.data(), static_cast<py::ssize_t>(text.size()), "backslashreplace"));
}

namespace {

std::string repr_of(const py::handle& value) {
  return std::string(py::repr(value)).substr(0, 80);
}

}  // namespace

std::uint64_t whole_argument(const std::string& name, const py::handle& value, std::uint64_t min,
                             std::uint64_t max) {
  const std::string rule =
      "must be a whole number from " + std::to_string(min) + " to " + std::to_string(max);
  // An int (or a NumPy integer), never a bool or a float that happens to be whole: 2.5 must not
  // become 2, nor True 1.
  if (PyBool_Check(value.ptr()) || !PyIndex_Check(value.ptr()))
    throw InputError(name, repr_of(value), rule);
  const py::int_ number = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  const unsigned long long n = PyLong_AsUnsignedLongLong(number.ptr());
  if (PyErr_Occurred()) {  // negative, or beyond 64 bits
    PyErr_Clear();
    throw InputError(name, repr_of(value), rule);
  }
  if (n < min || n > max) throw InputError(name, repr_of(value), rule);
  return n;
}

double real_argument(const std::string& name, const py::handle& value, double min,
                     bool min_inclusive, bool infinity, bool unbounded) {
  std::string rule = unbounded ? std::string("must be a number")
                               : "must be a number " + std::string(min_inclusive ? ">= " : "> ") +
                                     format_number(min);
  if (infinity) rule += " (or math.inf: no limit)";
  if (PyBool_Check(value.ptr()) || PyUnicode_Check(value.ptr()) ||
      !(PyFloat_Check(value.ptr()) || PyIndex_Check(value.ptr()) ||
        py::hasattr(value, "__float__")))
    throw InputError(name, repr_of(value), rule);
  const double x = PyFloat_AsDouble(value.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    throw InputError(name, repr_of(value), rule);
  }
  if (infinity && x == std::numeric_limits<double>::infinity()) return x;
  if (!std::isfinite(x) || (!unbounded && (min_inclusive ? x < min : x <= min)))
    throw InputError(name, repr_of(value), rule);
  return x;
}

bool bool_argument(const std::string& name, const py::handle& value) {
  // True or False only: 1 or "yes" would be a guess at what was meant.
  if (!PyBool_Check(value.ptr())) throw InputError(name, repr_of(value), "must be True or False");
  return value.ptr() == Py_True;
}

std::string text_argument(const std::string& name, const py::handle& value) {
  if (!PyUnicode_Check(value.ptr())) throw InputError(name, repr_of(value), "must be a str");
  return value.cast<std::string>();
}

InputError in_argument_terms(const InputError& error,
                             const std::vector<std::pair<std::string, std::string>>& names) {
  std::string field = error.field(), rule = error.rule();
  for (const auto& [library, argument] : names) {
    if (field == library) field = argument;
    for (std::size_t at; (at = rule.find(library)) != std::string::npos;)
      rule.replace(at, library.size(), argument);
  }
  // A free-form error (InputError::plain: a file that cannot be read) keeps its form.
  const bool plain =
      error.value().empty() && std::string(error.what()) == error.field() + ": " + error.rule();
  return plain ? InputError::plain(field, rule) : InputError(field, error.value(), rule);
}

namespace {

/// The exception types, created once and kept for the interpreter's lifetime.
PyObject* input_error_type = nullptr;
PyObject* numerical_error_type = nullptr;

void raise_input_error(const InputError& e) {
  py::object error = py::reinterpret_borrow<py::object>(input_error_type)(decoded(e.what()));
  error.attr("field") = decoded(e.field());
  error.attr("value") = decoded(e.value());
  error.attr("rule") = decoded(e.rule());
  PyErr_SetObject(input_error_type, error.ptr());
}

void raise_numerical_error(const NumericalError& e) {
  py::object error = py::reinterpret_borrow<py::object>(numerical_error_type)(decoded(e.what()));
  error.attr("computation") = decoded(e.computation());
  error.attr("field") = decoded(e.field());
  error.attr("value") = e.value();
  PyErr_SetObject(numerical_error_type, error.ptr());
}

}  // namespace

}  // namespace sentinel::python

PYBIND11_MODULE(_sentinel, m) {
  using namespace sentinel::python;
  m.doc() = "Sentinel's compiled core: import `sentinel` rather than this module (docs/python.md).";
  input_error_type = PyErr_NewExceptionWithDoc(
      "sentinel.InputError",
      "Bad input: a scenario, a keyword argument, a file. `field` names it, `value` is what "
      "was given and `rule` what is allowed, as in the CLI's messages.",
      PyExc_ValueError, nullptr);
  numerical_error_type = PyErr_NewExceptionWithDoc(
      "sentinel.NumericalError",
      "A computation produced a NaN or an infinity where a number must be finite "
      "(docs/numerics.md): a bug to report, with `computation`, `field` and `value`.",
      PyExc_ArithmeticError, nullptr);
  m.add_object("InputError", py::handle(input_error_type));
  m.add_object("NumericalError", py::handle(numerical_error_type));
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const sentinel::InputError& e) {
      raise_input_error(e);
    } catch (const sentinel::NumericalError& e) {
      raise_numerical_error(e);
    }
  });
  m.attr("JSON_FORMAT") = sentinel::kJsonFormat;
  bind_scenario(m);
  bind_results(m);
  bind_methods(m);
}
