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
    Scenario scenario;
  };
  std::vector<Source> scenarios;  ///< at least one
  /// Parameters varied (k, r), each over `from`..`to`: on a grid of `steps` values per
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
/// `base_directory`; the built-in scenario when absent), `vary` (k and/or r: {from, to,
/// steps}), `random` ({samples, seed}: sample the ranges instead of the grid), `methods` (a
/// list of `value` or {plan: {nodes, seed}}). Unknown keys and bad values are InputError naming
/// the field. At most 10⁷ cases.
BatchSpec parse_batch_spec(const std::string& text, const std::string& source,
                           const std::string& base_directory);

/// Runs case `index` and returns its result line: case, scenario, parameters, method (and its
/// nodes and seed), value and order. Deterministic: the same case gives the same line on any
/// machine, thread or process.
nlohmann::json run_batch_case(const BatchSpec& spec, std::size_t index);

}  // namespace sentinel
