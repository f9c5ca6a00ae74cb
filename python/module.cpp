// `_sentinel`, the compiled half of the Python module (docs/python.md): the exceptions, the
// conversions every binding shares, and the module itself. `sentinel.py` is the half users
// import.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "bindings.hpp"
#include "sentinel/finite.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/json_reader.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/result_reader.hpp"

namespace sentinel::python {

py::object to_python(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

std::string yaml_text(const py::handle& value, const std::string& field) {
  // NumPy arrays and scalars become lists and numbers, paths their text.
  const py::cpp_function plain([](const py::handle& object) -> py::object {
    if (py::hasattr(object, "tolist")) return object.attr("tolist")();
    if (py::hasattr(object, "__fspath__")) return py::module_::import("os").attr("fspath")(object);
    throw py::type_error("not JSON");
  });
  std::string json;
  try {
    json = py::module_::import("json")
               .attr("dumps")(value, py::arg("default") = plain)
               .cast<std::string>();
  } catch (const py::error_already_set&) {
    throw InputError(field, std::string(py::repr(value)).substr(0, 80), kJsonRule);
  }
  // json.dumps writes NaN, Infinity and -Infinity, which are not JSON; YAML spells them .nan,
  // .inf and -.inf. Outside strings only: a string may hold any of these words.
  std::string text;
  text.reserve(json.size());
  bool in_string = false;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      text += c;
      if (c == '\\' && i + 1 < json.size())
        text += json[++i];
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
      text += c;
    } else if (json.compare(i, 3, "NaN") == 0) {
      text += ".nan";
      i += 2;
    } else if (json.compare(i, 8, "Infinity") == 0) {
      text += ".inf";  // after a '-', -.inf
      i += 7;
    } else {
      text += c;
    }
  }
  return text;
}

namespace {

std::string repr_of(const py::handle& value) {
  return std::string(py::repr(value)).substr(0, 80);
}

/// A dict key as json.dumps writes it: a str as it is, a number or a constant as its text.
std::string key_text(const py::handle& key, const std::string& where) {
  if (PyUnicode_Check(key.ptr())) return key.cast<std::string>();
  if (key.ptr() == Py_True) return "true";
  if (key.ptr() == Py_False) return "false";
  if (key.is_none()) return "null";
  if (PyLong_Check(key.ptr()) || PyFloat_Check(key.ptr())) return py::str(key);
  throw InputError(where, repr_of(key), "keys must be strings");
}

/// `value` as JSON, `path` its place below the argument (".legs[0].waypoints[2]"), kept as
/// the walk goes so that an error names the element.
nlohmann::json converted(const py::handle& value, const std::string& field, std::string& path,
                         int depth) {
  const auto where = [&] { return field + path; };
  if (depth > kMaxJsonDepth)  // also what ends a list that holds itself
    throw InputError::plain(field, "is nested more than " + std::to_string(kMaxJsonDepth) +
                                       " levels deep (a list that holds itself?)");
  PyObject* o = value.ptr();
  if (o == Py_None) return nullptr;
  if (PyBool_Check(o)) return o == Py_True;
  if (PyLong_Check(o)) {
    int overflow = 0;
    const long long n = PyLong_AsLongLongAndOverflow(o, &overflow);
    if (overflow == 0) return n;
    if (overflow > 0) {
      const unsigned long long u = PyLong_AsUnsignedLongLong(o);
      if (!PyErr_Occurred()) return u;
      PyErr_Clear();
    }
    // Beyond 64 bits: a double, as a JSON reader takes such a number; 10**400 is beyond it.
    const double x = PyLong_AsDouble(o);
    if (PyErr_Occurred()) {
      PyErr_Clear();
      throw InputError(where(), repr_of(value), "must be a number within a double's range");
    }
    return x;
  }
  if (PyFloat_Check(o)) {  // NumPy's float64 too
    const double x = PyFloat_AsDouble(o);
    // JSON has no NaN, and no member of a Sentinel document may be one: named here, in the
    // scenario reader's words, as the CLI names a .nan in a scenario file.
    if (!std::isfinite(x)) throw InputError(where(), format_number(x), "must be a finite number");
    return x;
  }
  if (PyUnicode_Check(o)) {
    Py_ssize_t size = 0;
    const char* text = PyUnicode_AsUTF8AndSize(o, &size);
    if (text == nullptr) {  // a lone surrogate
      PyErr_Clear();
      throw InputError(where(), repr_of(value), "must be text that UTF-8 can hold");
    }
    return std::string(text, static_cast<std::size_t>(size));
  }
  const std::size_t mark = path.size();
  if (PyDict_Check(o)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, item] : py::reinterpret_borrow<py::dict>(value)) {
      const std::string name = key_text(key, where());
      path += '.';
      path += name;
      out[name] = converted(item, field, path, depth + 1);
      path.resize(mark);
    }
    return out;
  }
  if (PyList_Check(o) || PyTuple_Check(o)) {
    nlohmann::json out = nlohmann::json::array();
    std::size_t i = 0;
    for (const py::handle& item : py::reinterpret_borrow<py::sequence>(value)) {
      path += '[' + std::to_string(i++) + ']';
      out.push_back(converted(item, field, path, depth + 1));
      path.resize(mark);
    }
    return out;
  }
  // NumPy arrays and scalars become lists and numbers, paths their text.
  if (py::hasattr(value, "tolist"))
    return converted(value.attr("tolist")(), field, path, depth + 1);
  if (py::hasattr(value, "__fspath__"))
    return converted(py::module_::import("os").attr("fspath")(value), field, path, depth + 1);
  throw InputError(where(), repr_of(value), kJsonRule);
}

}  // namespace

nlohmann::json to_json(const py::handle& value, const std::string& field) {
  std::string path;
  return converted(value, field, path, 0);
}

py::str decoded(const std::string& text) {
  // Messages may quote the bytes of a file that is not UTF-8: shown escaped, never an error.
  return py::reinterpret_steal<py::str>(
      PyUnicode_DecodeUTF8(text.data(), static_cast<py::ssize_t>(text.size()), "backslashreplace"));
}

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

const py::object& Parameters::Arguments::operator[](const char* name) const {
  for (const auto& [parameter, value] : values_)
    if (std::strcmp(parameter, name) == 0) return value;
  throw std::logic_error(std::string("no parameter ") + name);  // a binding's own mistake
}

Parameters::Parameters(std::string function, std::size_t positional,
                       std::vector<Parameter> parameters)
    : function_(std::move(function)), positional_(positional), parameters_(std::move(parameters)) {}

std::string Parameters::names() const {
  std::string text;
  for (const Parameter& p : parameters_) text += (text.empty() ? "" : ", ") + std::string(p.name);
  return text;
}

Parameters::Arguments Parameters::bind(const py::args& args, const py::kwargs& kwargs) const {
  Arguments out;
  for (const Parameter& p : parameters_) out.values_.emplace_back(p.name, py::none());
  if (args.size() > positional_) {
    std::string names;
    for (std::size_t i = 0; i < positional_; ++i)
      names += (i == 0 ? "" : ", ") + std::string(parameters_[i].name);
    throw py::type_error(function_ + "() takes at most " + std::to_string(positional_) +
                         " positional argument" + (positional_ == 1 ? "" : "s") +
                         (positional_ > 0 ? " (" + names + ")" : "") + " but " +
                         std::to_string(args.size()) +
                         " were given; the others are keywords: " + names_after(positional_));
  }
  std::vector<bool> given(parameters_.size(), false);
  for (std::size_t i = 0; i < args.size(); ++i) {
    out.values_[i].second = py::reinterpret_borrow<py::object>(args[i]);
    given[i] = true;
  }
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::str(key);
    std::size_t i = 0;
    while (i < parameters_.size() && name != parameters_[i].name) ++i;
    if (i == parameters_.size())
      throw KeywordError("keyword", name,
                         "unknown keyword of " + function_ + "(); expected one of " + names());
    if (given[i])
      throw py::type_error(function_ + "() got multiple values for argument '" + name + "'");
    out.values_[i].second = py::reinterpret_borrow<py::object>(value);
    given[i] = true;
  }
  for (std::size_t i = 0; i < parameters_.size(); ++i)
    if (parameters_[i].default_text == nullptr && !given[i])
      throw py::type_error(function_ + "() missing required argument '" + parameters_[i].name +
                           "'");
  return out;
}

std::string Parameters::names_after(std::size_t first) const {
  std::string text;
  for (std::size_t i = first; i < parameters_.size(); ++i)
    text += (text.empty() ? "" : ", ") + std::string(parameters_[i].name);
  return text;
}

std::string Parameters::doc(const std::string& text) const {
  // `name(a=None, *, b=None)\n--\n\n`: CPython takes the line before "--" as the function's
  // __text_signature__ and leaves the rest as its __doc__.
  const bool method = function_.find('.') != std::string::npos;
  std::string signature = function_.substr(function_.rfind('.') + 1) + "(";
  // "self", not CPython's "$self": pybind11 binds its functions to a capsule, which "$self"
  // would stand for, and the method's own self would go unnamed.
  if (method) signature += parameters_.empty() ? "self" : "self, ";
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    if (i > 0) signature += ", ";
    if (i == positional_) signature += "*, ";
    signature += parameters_[i].name;
    if (parameters_[i].default_text != nullptr)
      signature += std::string("=") + parameters_[i].default_text;
  }
  return signature + ")\n--\n\n" + text;
}

void check_output_path(const std::string& field, const std::string& path) {
  check_writable_path(field, path);  // the CLI's own check and words (sentinel/io.hpp)
}

void write_output(const std::string& field, const std::string& path, const std::string& text) {
  check_output_path(field, path);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw InputError(field, path, std::string("cannot be written: ") + std::strerror(errno));
  out << text;
  out.close();
  if (!out) throw InputError(field, path, "cannot be written (is the disk full?)");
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
PyObject* keyword_error_type = nullptr;

void raise_input_error(const InputError& e, PyObject* type) {
  py::object error = py::reinterpret_borrow<py::object>(type)(decoded(e.what()));
  error.attr("field") = decoded(e.field());
  error.attr("value") = decoded(e.value());
  error.attr("rule") = decoded(e.rule());
  PyErr_SetObject(type, error.ptr());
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
  // An InputError, with field, value and rule as every other, and a TypeError, which Python
  // raises for an unknown keyword and code may already catch.
  const py::tuple keyword_bases =
      py::make_tuple(py::handle(input_error_type), py::handle(PyExc_TypeError));
  keyword_error_type = PyErr_NewExceptionWithDoc(
      "sentinel.KeywordError",
      "An unknown keyword argument: an InputError whose `value` is the keyword and whose `rule` "
      "lists the function's keywords, and a TypeError, as Python raises for one.",
      keyword_bases.ptr(), nullptr);
  m.add_object("InputError", py::handle(input_error_type));
  m.add_object("KeywordError", py::handle(keyword_error_type));
  m.add_object("NumericalError", py::handle(numerical_error_type));
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const KeywordError& e) {
      raise_input_error(e, keyword_error_type);
    } catch (const sentinel::InputError& e) {
      raise_input_error(e, input_error_type);
    } catch (const sentinel::NumericalError& e) {
      raise_numerical_error(e);
    }
  });
  m.attr("JSON_FORMAT") = sentinel::kJsonFormat;
  bind_scenario(m);
  bind_results(m);
  bind_methods(m);
}
