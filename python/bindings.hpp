// The Python module's private parts (docs/python.md): the scenario and result objects it hands
// out, and the conversions every binding shares.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "sentinel/closed_loop.hpp"
#include "sentinel/error.hpp"
#include "sentinel/feasibility_map.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/result_reader.hpp"
#include "sentinel/scenario.hpp"
#include "sentinel/stop_condition.hpp"

namespace sentinel::python {
namespace py = pybind11;

/// A scenario as the module holds it: the validated game, and the `closed_loop` section of the
/// file or dict it was read from (docs/closed-loop.md "Settings"), which `run()` flies with as
/// `sentinel run` does.
struct PyScenario {
  Scenario scenario;
  std::optional<ClosedLoopSettings> closed_loop;
};

/// A result of any method: the JSON document the CLI's `--json` writes for it, and what the
/// library's readers make of it (read_result for every result's members, read_map for a map's
/// grid), which the attributes expose; the module itself reads no member of it. The trajectory
/// is held once, in flat arrays that NumPy views without copying (`Result.trajectory`);
/// `document()` puts it back, number for number.
class PyResult {
 public:
  /// From a method's document as the CLI builds it (its trajectory is moved into the arrays).
  /// InputError (naming the member) when the library's reader refuses it.
  explicit PyResult(nlohmann::json document);

  /// The document as the CLI writes it.
  nlohmann::json document() const;
  /// The document without its trajectory (the members as JSON, for result["member"]).
  const nlohmann::json& fields() const { return fields_; }
  const std::string& kind() const { return kind_; }
  /// What read_result read (every kind but a map).
  const std::optional<ResultDocument>& read() const { return read_; }
  /// What read_map read (a map).
  const std::optional<FeasibilityMap>& map() const { return map_; }

  bool has_trajectory() const { return has_trajectory_; }
  std::size_t samples() const { return t_.size(); }
  std::size_t evader_count() const { return evader_count_; }
  const std::vector<double>& times() const { return t_; }
  /// (samples, 2) doubles, row-major.
  const std::vector<double>& pursuer() const { return pursuer_; }
  /// A vehicle's heading per sample (empty for a point pursuer).
  const std::vector<double>& heading() const { return heading_; }
  /// (evaders, samples, 2) doubles, row-major.
  const std::vector<double>& evaders() const { return evaders_; }

 private:
  nlohmann::json fields_;
  std::string kind_;
  std::optional<ResultDocument> read_;
  std::optional<FeasibilityMap> map_;
  bool has_trajectory_ = false;
  std::size_t evader_count_ = 0;
  std::vector<double> t_, pursuer_, heading_, evaders_;
};

/// What a value that JSON cannot hold breaks.
inline constexpr const char* kJsonRule =
    "must be made of dicts, lists, finite numbers within a double's range, and strings";
/// A Python value as the text of a scenario file (json.dumps; NumPy arrays as lists), a NaN or
/// an infinity written as YAML's .nan or .inf, which the scenario reader takes to its
/// finiteness rule; InputError naming `field` when the value holds something JSON cannot.
std::string yaml_text(const py::handle& value, const std::string& field);
/// `text` as a Python str, bytes that are not UTF-8 escaped.
py::str decoded(const std::string& text);

/// A path argument (str, bytes or os.PathLike) as the file system's text.
inline std::string path_text(const py::handle& path) {
  return py::module_::import("os").attr("fsdecode")(path).cast<std::string>();
}

/// The JSON value as Python objects (dict, list, float, int, str, bool, None).
py::object to_python(const nlohmann::json& value);
/// A Python value (dicts, lists, tuples, numbers, strings, NumPy arrays) as JSON; InputError
/// naming `field` when it holds something JSON cannot (a set, an object), and naming the
/// element (`waypoints[3][1] = nan: must be a finite number`) for a NaN or an infinity, which
/// no member of Sentinel's documents may be, as the scenario reader words it.
nlohmann::json to_json(const py::handle& value, const std::string& field);

/// An unknown keyword argument: an InputError (field "keyword", the keyword as value, the rule
/// naming the function and listing its keywords, as the CLI words an unknown command), which
/// the module raises as sentinel.KeywordError, both an InputError and the TypeError Python
/// raises for one.
class KeywordError : public InputError {
 public:
  using InputError::InputError;
};

/// A function's parameters as Python would declare them, `plan(scenario=None, *, nodes=None)`:
/// the first `positional` may be given by position, every one by name. The bindings take
/// (*args, **kwargs) and bind them with this, because pybind11's own matching answers an
/// unknown keyword with a dump of the signature that does not say which keyword is wrong.
class Parameters {
 public:
  struct Parameter {
    const char* name;
    /// Shown in the signature ("None", "False", "'plan'"); nullptr: required.
    const char* default_text;
  };
  /// What bind() returns: each parameter's value, None where not given.
  class Arguments {
   public:
    /// The value of parameter `name` (which must be one of the function's).
    const py::object& operator[](const char* name) const;

   private:
    friend class Parameters;
    std::vector<std::pair<const char*, py::object>> values_;
  };

  Parameters(std::string function, std::size_t positional, std::vector<Parameter> parameters);
  /// `args` and `kwargs` bound to the parameters: KeywordError for an unknown keyword,
  /// TypeError (Python's words) for too many positional arguments or a parameter given twice.
  Arguments bind(const py::args& args, const py::kwargs& kwargs) const;
  /// `text` after the signature line and CPython's "--" marker, so that help() shows the
  /// signature and inspect.signature() reads it (bind with py::options'
  /// disable_function_signatures, or pybind11 puts its (*args, **kwargs) first).
  std::string doc(const std::string& text) const;
  /// The names, comma-separated ("scenario, nodes, time_budget, ...").
  std::string names() const;

 private:
  std::string names_after(std::size_t first) const;

  std::string function_;
  std::size_t positional_;
  std::vector<Parameter> parameters_;
};

/// Checks, before anything is written, that `path` can be written as the CLI checks the files
/// it is to write (src/cli/outputs.cpp), with its words: InputError naming `field` and the
/// path when it is a directory or its directory does not exist.
void check_output_path(const std::string& field, const std::string& path);
/// Writes `text` to `path` (check_output_path first); InputError naming `field` on failure.
void write_output(const std::string& field, const std::string& path, const std::string& text);

/// The keyword argument `name` as a whole number from `min` to `max`; InputError naming it
/// with its value and the rule otherwise (a bool, a float, a string are refused, not cast).
std::uint64_t whole_argument(const std::string& name, const py::handle& value, std::uint64_t min,
                             std::uint64_t max);
/// The keyword argument `name` as a real number: finite, and at least `min` (more than it when
/// `!min_inclusive`), or +inf when `infinity`; `unbounded`: any finite number.
double real_argument(const std::string& name, const py::handle& value, double min,
                     bool min_inclusive, bool infinity = false, bool unbounded = false);
/// The keyword argument `name` as a string.
std::string text_argument(const std::string& name, const py::handle& value);
/// True or False; InputError naming `name` otherwise.
bool bool_argument(const std::string& name, const py::handle& value);

/// `error` with the library's field names (e.g. "planner.max_nodes") replaced by the keyword
/// arguments that set them ("nodes"), in its field and its rule.
InputError in_argument_terms(const InputError& error,
                             const std::vector<std::pair<std::string, std::string>>& names);

/// The scenario argument of a method: a Scenario, a path (str or os.PathLike) or a dict; None
/// gives `fallback`.
PyScenario scenario_argument(const py::handle& value, const Scenario& fallback);

/// Runs `work(stop)` on a thread of its own, the GIL released, while the calling thread (where
/// Python handles signals) checks them every 0.1 s: Ctrl-C sets the stop's cancel flag, the
/// work ends within a moment (the library honours it), and KeyboardInterrupt is raised here
/// once it has, with no result. An exception of the work is raised here as it is.
template <class Work>
auto interruptible(Work&& work) -> decltype(work(StopCondition{})) {
  using Value = decltype(work(StopCondition{}));
  std::atomic<bool> cancel{false};
  std::optional<Value> value;
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::thread worker([&] {
    try {
      value.emplace(work(StopCondition::cancelled(cancel)));
    } catch (...) {
      failure = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex);
    done = true;
    finished.notify_one();
  });
  bool interrupted = false;
  for (;;) {
    {
      py::gil_scoped_release unlocked;
      std::unique_lock<std::mutex> lock(mutex);
      if (finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return done; })) break;
    }
    if (!interrupted && PyErr_CheckSignals() != 0) {
      interrupted = true;  // the KeyboardInterrupt stays set; raised once the work is back
      cancel = true;
    }
  }
  worker.join();
  if (interrupted) throw py::error_already_set();
  if (failure) std::rethrow_exception(failure);
  return std::move(*value);
}

void bind_scenario(py::module_& m);
void bind_results(py::module_& m);
void bind_methods(py::module_& m);

}  // namespace sentinel::python
