// Sweeps: many games described by one spec file (scenarios × parameter values × methods), each
// a numbered case whose result is one JSON line (docs/maps.md "Sweeps").
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sentinel/feasibility_map.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel {

/// How a case is judged: the one-by-one policy (as `sentinel value`) or the tree planner with
/// a node limit and a seed (as `sentinel plan --nodes N --seed S`). No time budgets: a sweep's
/// results must not depend on the machine.
struct BatchMethod {
  MapMethod method = MapMethod::value;
  std::size_t nodes = 1000;
  std::uint64_t seed = 1;
};

struct BatchSpec {
  struct Source {
    std::string name;  ///< as the spec names it ("built-in" when it names none)
    std::string path;  ///< the file read (relative to the spec's directory); "" for built-in
    Scenario scenario;
  };
  std::vector<Source> scenarios;  ///< at least one
  /// Parameters varied (k, r, turn_radius), each over `from`..`to`: on a grid of `steps` values per
  /// parameter (both ends included; the cases are their product), or, with `samples`, at that
  /// many points drawn uniformly from the ranges with the spec's seed.
  std::vector<ParameterRange> parameters;
  std::vector<std::size_t> steps;
  std::size_t samples = 0;  ///< 0: the grid
  std::uint64_t sample_seed = 1;
  std::vector<BatchMethod> methods;  ///< at least one
  /// The parameter points, in case order (one empty point when nothing is varied).
  std::vector<std::vector<double>> points;
  nlohmann::json source;  ///< the spec itself, as JSON, for the results file's header

  /// Cases: scenarios × points × methods, numbered scenario-major, then point, then method.
  std::size_t case_count() const { return scenarios.size() * points.size() * methods.size(); }
};

/// Parses a batch spec (YAML or JSON): `scenarios` (a list of files, relative to
/// `base_directory`; the built-in scenario when absent), `vary` (k, r and/or turn_radius: {from,
/// to, steps}), `random` ({samples, seed}: sample the ranges instead of the grid), `methods` (a
/// list of `value` or {plan: {nodes, seed}}). Unknown keys and bad values are InputError naming
/// the field. At most 10⁷ cases.
BatchSpec parse_batch_spec(const std::string& text, const std::string& source,
                           const std::string& base_directory);

/// Runs case `index` and returns its result line: case, scenario, parameters, method (and its
/// nodes and seed), value and order. Deterministic: the same case gives the same line on any
/// machine, thread or process.
nlohmann::json run_batch_case(const BatchSpec& spec, std::size_t index,
                              const StopCondition& stop = {});

/// The part of a sweep one run owns: shard `index` of `count`, the cases with index ≡ index
/// (mod count), for job arrays.
struct BatchShard {
  std::size_t index = 0, count = 1;
};
/// The cases a run owns, in order: every case, or its shard's.
std::vector<std::size_t> owned_cases(std::size_t count, const std::optional<BatchShard>& shard);

/// A results file's first line (kind "batch"): what it holds — the spec, the scenarios'
/// contents, the case count and the shard — so that a resumed run or a merge can check that
/// it continues the very same sweep.
nlohmann::json batch_header(const BatchSpec& spec, const std::optional<BatchShard>& shard);

/// One result line read back: its case, method (with a plan's nodes and seed) and value.
struct BatchLine {
  std::size_t case_index = 0;
  std::string method;
  std::size_t nodes = 0;
  std::uint64_t seed = 0;
  std::optional<Outcome> value;  ///< none when the case was outside the model
  int time_limited = 0;          ///< evaders still free at the time limit (among the escapes)
  std::string text;              ///< the line as written
};

/// One result line (its JSON, its text) read back; InputError naming `field` when it is not the
/// line Sentinel writes (the fields that resume, merge and the summary read).
BatchLine read_batch_line(const nlohmann::json& line, const std::string& field, std::string text);

/// A results file read back: its header, its complete lines in file order, and where the last
/// complete line ends (a killed run may leave half a line after it: everything from the first
/// line that is not whole JSON is left out, to be computed again).
struct BatchResults {
  nlohmann::json header;
  std::optional<BatchShard> shard;
  std::size_t cases = 0;  ///< the whole sweep's case count, from the header
  std::vector<BatchLine> lines;
  std::size_t valid_bytes = 0;
};
/// The one reader of results files; InputError naming `source` (and the line) for a file that
/// is not one, or a whole line that is not a result line.
BatchResults read_batch_results(const std::string& text, const std::string& source);

}  // namespace sentinel
