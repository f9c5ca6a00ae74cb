// The methods (docs/python.md "Methods"): value, simulate, plan, optimize, run and map, each the
// library call its CLI command makes, with the command's flags as keyword arguments (same
// defaults, same rules, errors naming the keyword), its JSON as the PyResult, and the GIL released
// while it computes.
#include <atomic>
#include <exception>
#include <limits>
#include <thread>

#include "bindings.hpp"
#include "sentinel/feasibility_map.hpp"
#include "sentinel/io.hpp"
#include "sentinel/optimal_control.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/result_reader.hpp"

namespace sentinel::python {
namespace {

constexpr std::uint64_t kAnySeed = std::numeric_limits<std::uint64_t>::max();

bool given(const py::object& value) {
  return !value.is_none();
}

/// "I=KIND" texts (a list), or {I: "KIND"} (a dict), as `--evader-policy` takes them.
std::vector<EvaderPolicyAssignment> policy_assignments(const py::object& value) {
  std::vector<EvaderPolicyAssignment> out;
  if (value.is_none()) return out;
  std::vector<std::string> texts;
  if (py::isinstance<py::dict>(value)) {
    for (const auto& [evader, kind] : value.cast<py::dict>())
      texts.push_back(std::string(py::str(evader)) + "=" + text_argument("evader_policies", kind));
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    for (const py::handle& text : value) texts.push_back(text_argument("evader_policies", text));
  } else {
    throw InputError("evader_policies", std::string(py::repr(value)).substr(0, 60),
                     "must be a list of \"I=KIND\" texts or a dict {I: \"KIND\"}");
  }
  for (const std::string& text : texts) {
    const auto [evader, policy] = parse_evader_policy(text, "evader_policies");
    out.push_back({evader, policy, "evader_policies"});
  }
  return out;
}

/// A waypoints argument as `--waypoints`/`--plan` files are read: a PyResult, a dict of one, or
/// a list (or (k, 2) array) of points.
ResultDocument path_argument(const py::object& value, const std::string& name) {
  if (value.is_none()) return read_path_document(nlohmann::json::array(), name);
  if (py::isinstance<PyResult>(value))
    return read_path_document(value.cast<const PyResult&>().document(), name);
  return read_path_document(to_json(value, name), name);
}

std::vector<int> order_argument(const py::object& value, std::size_t evaders) {
  std::vector<int> order;
  if (value.is_none()) return order;
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value))
    throw InputError("order", std::string(py::repr(value)).substr(0, 60),
                     "must be a list of evader indices, each evader once");
  for (const py::handle& i : value)
    order.push_back(static_cast<int>(whole_argument("order", i, 0, 63)));
  validate_order(order, evaders, "order");
  return order;
}

std::shared_ptr<PyResult> value_method(const py::object& scenario) {
  const PyScenario s = scenario_argument(scenario, default_scenario());
  nlohmann::json j;
  {
    py::gil_scoped_release unlocked;
    j = result_to_json(s.scenario, policy_result(s.scenario), "value");
  }
  return std::make_shared<PyResult>(std::move(j));
}

std::shared_ptr<PyResult> simulate_method(const py::object& scenario, const py::object& waypoints,
                                          const py::object& order,
                                          const py::object& evader_policies, const py::object& seed,
                                          bool scenario_override) {
  const ResultDocument file = path_argument(waypoints, "waypoints");
  if (scenario_override && scenario.is_none())
    throw InputError("scenario_override", "True", "needs a scenario to fly the waypoints on");
  Scenario sc;
  if (given(scenario)) {
    sc = scenario_argument(scenario, default_scenario()).scenario;
    if (file.scenario && !scenario_override &&
        scenario_to_json(sc) != scenario_to_json(*file.scenario))
      throw InputError("scenario", "given",
                       "differs from the scenario of the waypoints' result (the one it was made "
                       "for); leave it out to replay the result as made, or pass "
                       "scenario_override=True to fly its waypoints on it");
  } else {
    sc = file.scenario ? *file.scenario : default_scenario();
  }
  std::vector<int> played = file.result.flight.order;
  if (given(order))
    played = order_argument(order, sc.evader_count());
  else if (!played.empty())
    validate_order(played, sc.evader_count(), "waypoints order");
  const std::vector<PursuerLeg> legs = legs_in_arena(file, sc.arena, "");
  const std::uint64_t policy_seed = given(seed) ? whole_argument("seed", seed, 0, kAnySeed) : 1;
  const std::vector<EvaderPolicyAssignment> assignments = policy_assignments(evader_policies);
  nlohmann::json j;
  {
    py::gil_scoped_release unlocked;
    FlightOptions options;
    options.evader_policies = assignments;
    options.seed = policy_seed;
    j = simulation_to_json(
        sc,
        flown_result(sc, file.result.method.empty() ? "file" : file.result.method, {legs, played},
                     options),
        assignments);
  }
  return std::make_shared<PyResult>(std::move(j));
}

/// The planner's settings from plan()'s keywords, as `sentinel plan` reads its flags.
/// threads=N: 0 (every core) to 1024; more than the machine's cores is clamped to them with one
/// Python warning, as the CLI does (results are the same for any thread count; TBB would
/// print its own warning on stderr).
std::size_t threads_argument(const py::object& value) {
  const std::size_t threads = whole_argument("threads", value, 0, 1024);
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  if (threads <= cores) return threads;
  const std::string message = "threads=" + std::to_string(threads) +
                              " is more than this machine's " + std::to_string(cores) +
                              (cores == 1 ? " core" : " cores") + "; using " +
                              std::to_string(cores) + " (the results are the same)";
  if (PyErr_WarnEx(PyExc_UserWarning, message.c_str(), 1) != 0) throw py::error_already_set();
  return cores;
}

PlannerSettings planner_settings(const py::object& nodes, const py::object& time_budget,
                                 const py::object& seed, const py::object& min_spacing,
                                 const py::object& gamma, const py::object& epsilon,
                                 const py::object& rewire, const py::object& connect_candidates,
                                 const py::object& rewire_lateness, const py::object& threads) {
  PlannerSettings s;  // every default is the library's own
  s.set_limits(given(nodes)
                   ? std::optional<std::size_t>(whole_argument("nodes", nodes, 0, 10'000'000))
                   : std::nullopt,
               given(time_budget)
                   ? std::optional<double>(real_argument("time_budget", time_budget, 0.0, true))
                   : std::nullopt);
  if (s.max_nodes == 0 && s.time_budget == 0.0)
    throw InputError(given(nodes) ? "nodes" : "time_budget", "0",
                     "a run needs a node limit (nodes=N), a time budget (time_budget=S), or both");
  if (given(seed)) s.seed = whole_argument("seed", seed, 0, kAnySeed);
  if (given(min_spacing)) s.min_spacing = real_argument("min_spacing", min_spacing, 0.0, true);
  if (given(gamma)) s.gamma = real_argument("gamma", gamma, 0.0, true);
  if (given(epsilon)) s.choose_type_epsilon = real_argument("epsilon", epsilon, 0.0, false);
  if (given(rewire)) {
    const std::string rule = text_argument("rewire", rewire);
    if (rule != "subtree" && rule != "node")
      throw InputError("rewire", rule, "must be subtree or node");
    s.rewire_rule = rule == "node" ? RewireRule::node : RewireRule::subtree;
  }
  if (given(connect_candidates))
    s.connect_candidates = whole_argument("connect_candidates", connect_candidates, 0, 1'000'000);
  if (given(rewire_lateness))
    s.rewire_lateness = real_argument("rewire_lateness", rewire_lateness, 0.0, true, true);
  if (given(threads)) s.threads = threads_argument(threads);
  try {
    s.validate();
  } catch (const InputError& e) {
    throw in_argument_terms(e, {{"planner.max_nodes", "nodes"},
                                {"planner.time_budget", "time_budget"},
                                {"planner.seed", "seed"},
                                {"planner.min_spacing", "min_spacing"},
                                {"planner.gamma", "gamma"},
                                {"planner.choose_type_epsilon", "epsilon"},
                                {"planner.connect_candidates", "connect_candidates"},
                                {"planner.rewire_lateness", "rewire_lateness"},
                                {"planner.threads", "threads"}});
  }
  return s;
}

std::shared_ptr<PyResult> plan_method(const py::object& scenario, PlannerSettings settings,
                                      bool default_limits, bool tree, const py::object& snapshots,
                                      const py::object& progress, const py::object& progress_type) {
  const PyScenario s = scenario_argument(scenario, default_scenario());
  // No limit given: the library's defaults for this game's size, as `sentinel plan` takes them.
  if (default_limits) settings.set_default_limits(s.scenario);
  std::vector<std::size_t> counts;
  if (given(snapshots)) {
    const std::string rule = "must be increasing positive node counts, e.g. [80, 200, 400]";
    if (!py::isinstance<py::sequence>(snapshots) || py::isinstance<py::str>(snapshots))
      throw InputError("snapshots", std::string(py::repr(snapshots)).substr(0, 60), rule);
    for (const py::handle& count : snapshots) {
      counts.push_back(whole_argument("snapshots", count, 1, 10'000'000));
      if (counts.size() > 1 && counts.back() <= counts[counts.size() - 2])
        throw InputError("snapshots", std::string(py::repr(snapshots)).substr(0, 60), rule);
    }
    if (settings.max_nodes > 0 && !counts.empty() && counts.back() > settings.max_nodes)
      throw InputError("snapshots", std::to_string(counts.back()),
                       "asks for more nodes than the run will grow (nodes=" +
                           std::to_string(settings.max_nodes) + ")");
  }
  if (given(progress) && !PyCallable_Check(progress.ptr()))
    throw InputError("progress", std::string(py::repr(progress)).substr(0, 60),
                     "must be callable: progress(p) with p a sentinel.Progress");

  // The callback runs on this thread, with the GIL taken back for it. An exception it raises
  // (KeyboardInterrupt from Ctrl-C among them: signals are checked at every report, at least
  // every 0.1 s) stops the growth and is raised again once the planner has returned; a
  // callback that returns False stops it too, and the plan of the tree so far is returned.
  std::atomic<bool> cancel{false};
  std::exception_ptr failure;
  const ProgressCallback report = [&](const PlannerProgress& p) {
    if (cancel.load()) return;
    py::gil_scoped_acquire locked;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (given(progress)) {
        const py::object answer = progress(progress_type(p.nodes, p.seconds, p.best, p.improved));
        if (answer.ptr() == Py_False) cancel = true;
      }
    } catch (...) {
      failure = std::current_exception();
      cancel = true;
    }
  };
  nlohmann::json j;
  {
    py::gil_scoped_release unlocked;
    PlanOptions options;
    options.progress = report;
    options.snapshot_nodes = counts;
    options.keep_tree = tree;
    options.stop = StopCondition::cancelled(cancel);
    const Plan result = plan(s.scenario, settings, options);
    j = plan_to_json(s.scenario, result, counts);
  }
  if (failure) std::rethrow_exception(failure);
  return std::make_shared<PyResult>(std::move(j));
}

std::shared_ptr<PyResult> optimize_method(const py::object& scenario, const py::object& init,
                                          const py::object& nodes, const py::object& seed,
                                          const py::object& sharpness, const py::object& intervals,
                                          const py::object& mesh_tolerance,
                                          const py::object& max_refinements,
                                          const py::object& max_iterations,
                                          const py::object& time_budget) {
  OptimizeSettings s;
  const std::string guess = given(init) ? text_argument("init", init) : "plan";
  if (guess != "plan" && guess != "straight")
    throw InputError("init", guess,
                     "must be plan (start from a tree plan) or straight (the one-by-one chase)");
  s.init = guess == "plan" ? InitialGuess::plan : InitialGuess::straight;
  if (s.init == InitialGuess::straight) {
    if (given(nodes)) throw InputError("nodes", py::repr(nodes), "only applies to init=\"plan\"");
    if (given(seed)) throw InputError("seed", py::repr(seed), "only applies to init=\"plan\"");
  }
  if (given(nodes)) s.planner.max_nodes = whole_argument("nodes", nodes, 1, 10'000'000);
  if (given(seed)) s.planner.seed = whole_argument("seed", seed, 0, kAnySeed);
  if (given(sharpness)) s.sharpness = real_argument("sharpness", sharpness, 0.0, false);
  if (given(intervals)) s.intervals = whole_argument("intervals", intervals, 2, 1000);
  if (given(mesh_tolerance))
    s.mesh_tolerance = real_argument("mesh_tolerance", mesh_tolerance, 0.0, false);
  if (given(max_refinements))
    s.max_refinements = whole_argument("max_refinements", max_refinements, 0, 20);
  if (given(max_iterations))
    s.max_iterations = whole_argument("max_iterations", max_iterations, 1, 1'000'000);
  if (given(time_budget)) s.time_budget = real_argument("time_budget", time_budget, 0.0, true);
  try {
    s.validate();
  } catch (const InputError& e) {
    throw in_argument_terms(e, {{"optimize.sharpness", "sharpness"},
                                {"optimize.intervals", "intervals"},
                                {"optimize.mesh_tolerance", "mesh_tolerance"},
                                {"optimize.max_refinements", "max_refinements"},
                                {"optimize.max_iterations", "max_iterations"},
                                {"optimize.time_budget", "time_budget"},
                                {"planner.max_nodes", "nodes"},
                                {"planner.seed", "seed"}});
  }
  const PyScenario sc = scenario_argument(scenario, default_scenario());
  nlohmann::json j = interruptible([&](const StopCondition& stop) {
    return optimization_to_json(sc.scenario, optimize(sc.scenario, s, stop));
  });
  return std::make_shared<PyResult>(std::move(j));
}

struct RunArguments {
  py::object scenario, plan, nodes, seed, replan_hz, replan_budget, replan_nodes, replan_background,
      noise, heading_noise, latency, dropout, control_rate, evader_policies, trials, threads;
};

std::shared_ptr<PyResult> run_method(const RunArguments& a) {
  if (given(a.plan) && given(a.nodes))
    throw InputError("nodes", py::repr(a.nodes),
                     "plans the run; with plan=... the plan is flown instead: give one");
  std::optional<ResultDocument> file;
  if (given(a.plan)) file = path_argument(a.plan, "plan");
  PyScenario s;
  if (given(a.scenario))
    s = scenario_argument(a.scenario, default_robot_scenario());
  else if (file && file->scenario)
    s.scenario = *file->scenario;
  else
    s.scenario = default_robot_scenario();

  // The scenario's closed_loop section, then the keywords over it, as `sentinel run` reads a
  // file's section and its flags; an error about a value a keyword set names the keyword.
  ClosedLoopSettings settings = s.closed_loop.value_or(ClosedLoopSettings{});
  std::vector<std::pair<std::string, std::string>> names;
  const auto real = [&](const py::object& value, const char* keyword, const char* field,
                        double& target) {
    if (!given(value)) return;
    target = real_argument(keyword, value, 0.0, true, false, true);
    names.emplace_back(field, keyword);
  };
  real(a.replan_hz, "replan_hz", "closed_loop.replan.rate", settings.replan.rate);
  real(a.replan_budget, "replan_budget", "closed_loop.replan.budget", settings.replan.budget);
  real(a.noise, "noise", "closed_loop.motion_capture.position_noise",
       settings.motion_capture.position_noise);
  real(a.heading_noise, "heading_noise", "closed_loop.motion_capture.heading_noise",
       settings.motion_capture.heading_noise);
  real(a.latency, "latency", "closed_loop.motion_capture.latency", settings.motion_capture.latency);
  real(a.dropout, "dropout", "closed_loop.motion_capture.dropout", settings.motion_capture.dropout);
  real(a.control_rate, "control_rate", "closed_loop.control_rate", settings.control_rate);
  if (given(a.replan_nodes)) {
    settings.replan.nodes = whole_argument("replan_nodes", a.replan_nodes, 2, 10'000'000);
    names.emplace_back("closed_loop.replan.nodes", "replan_nodes");
  }
  if (given(a.replan_background) && bool_argument("replan_background", a.replan_background)) {
    // As `sentinel run --replan-background`: the loop paced to the wall clock, the replans
    // racing it on a thread of their own, as on a vehicle.
    if (settings.replan.rate == 0.0)
      throw InputError("replan_background", "True",
                       "applies to replanning only: give replan_hz (or closed_loop.replan.rate)");
    settings.replan.background = true;
    settings.real_time = true;
  }
  if (given(a.seed)) settings.seed = whole_argument("seed", a.seed, 0, kAnySeed);
  if (given(a.evader_policies)) settings.evader_policies = policy_assignments(a.evader_policies);
  const std::size_t trials = given(a.trials) ? whole_argument("trials", a.trials, 1, 1'000'000) : 0;
  if (given(a.threads) && !given(a.trials))
    throw InputError("threads", py::repr(a.threads), "only applies to trials=N; give trials");
  const std::size_t threads = given(a.threads) ? threads_argument(a.threads) : 0;
  try {
    settings.validate(s.scenario);
  } catch (const InputError& e) {
    throw in_argument_terms(e, names);
  }

  PlannerSettings planner;
  if (file) {
    if (file->scenario && scenario_to_json(*file->scenario) != scenario_to_json(s.scenario))
      throw InputError("plan", "given",
                       "was made for another scenario than the one given (give the scenario it "
                       "was made for)");
  } else {
    planner.max_nodes =
        given(a.nodes) ? whole_argument("nodes", a.nodes, 1, 10'000'000) : kRunPlanNodes;
    planner.seed = settings.seed;
  }
  nlohmann::json j = interruptible([&](const StopCondition& stop) {
    PlanOptions options;
    options.stop = stop;
    const sentinel::Result flown = file ? path_result(s.scenario, *file, "plan ")
                                        : sentinel::plan(s.scenario, planner, options).result;
    const ClosedLoopResult result = run_closed_loop(s.scenario, flown, settings, stop);
    std::optional<TrialsSummary> summary;
    if (trials > 0) summary = run_trials(s.scenario, flown, settings, trials, threads, stop);
    return run_to_json(s.scenario, settings, result, summary ? &*summary : nullptr);
  });
  return std::make_shared<PyResult>(std::move(j));
}

std::string grid_text(const py::object& grid) {
  if (PyIndex_Check(grid.ptr()) && !PyBool_Check(grid.ptr()))
    return std::to_string(whole_argument("grid", grid, 0, 1'000'000));
  if (py::isinstance<py::tuple>(grid) || py::isinstance<py::list>(grid)) {
    const py::sequence pair = grid.cast<py::sequence>();
    if (pair.size() != 2)
      throw InputError("grid", py::repr(grid), "must be N, (columns, rows) or \"NxM\"");
    return std::to_string(whole_argument("grid", pair[0], 0, 1'000'000)) + "x" +
           std::to_string(whole_argument("grid", pair[1], 0, 1'000'000));
  }
  return text_argument("grid", grid);
}

std::string vary_text(const py::object& vary) {
  if (!py::isinstance<py::dict>(vary)) return text_argument("vary", vary);
  // {"k": (1.1, 2), "r": (0, 0.5)}: the CLI's "k=1.1:2,r=0:0.5", each number written exactly.
  std::string text;
  for (const auto& [name, range] : vary.cast<py::dict>()) {
    const std::string key = py::str(name);
    const std::string field = "vary " + key;
    if (!py::isinstance<py::sequence>(range) || py::len(range) != 2)
      throw InputError(field, py::repr(range), "must be a range (from, to)");
    const py::sequence ends = range.cast<py::sequence>();
    const auto exact = [&](const py::handle& x) {
      return std::string(py::repr(py::float_(real_argument(field, x, 0.0, true, false, true))));
    };
    text += (text.empty() ? "" : ",") + key + "=" + exact(ends[0]) + ":" + exact(ends[1]);
  }
  return text;
}

std::shared_ptr<PyResult> map_method(const py::object& scenario, const py::object& vary,
                                     const py::object& grid, const py::object& method,
                                     const py::object& nodes, const py::object& time_budget,
                                     const py::object& seed, const py::object& threads) {
  const PyScenario sc = scenario_argument(scenario, default_scenario());
  MapSettings s;
  parse_map_layout(given(vary) ? vary_text(vary) : "pursuer", given(grid) ? grid_text(grid) : "41",
                   s, "vary", "grid");
  const std::string how = given(method) ? text_argument("method", method) : "value";
  if (how != "value" && how != "plan")
    throw InputError("method", how, "must be value (the one-by-one policy) or plan");
  s.method = how == "plan" ? MapMethod::plan : MapMethod::value;
  if (s.method == MapMethod::value)
    for (const auto& [keyword, value] : {std::pair<const char*, const py::object&>{"nodes", nodes},
                                         {"time_budget", time_budget},
                                         {"seed", seed}})
      if (given(value))
        throw InputError(keyword, py::repr(value), "only applies to method=\"plan\"");
  // A budget alone: that long per cell.
  s.planner.set_limits(
      given(nodes) ? std::optional<std::size_t>(whole_argument("nodes", nodes, 1, 10'000'000))
                   : std::nullopt,
      given(time_budget)
          ? std::optional<double>(real_argument("time_budget", time_budget, 0.0, false))
          : std::nullopt);
  if (given(seed)) s.planner.seed = whole_argument("seed", seed, 0, kAnySeed);
  if (given(threads)) s.threads = threads_argument(threads);
  try {
    s.validate(sc.scenario);
  } catch (const InputError& e) {
    std::string field = e.field();
    if (field == "map.evader" || field == "map.parameters") field = "vary";
    if (field == "map.k" || field == "map.r" || field == "map.turn_radius")
      field = "vary " + field.substr(4);
    if (field == "map.rows" || field == "map.columns") field = "grid";
    if (field.rfind("planner.", 0) == 0)
      field = field.substr(8) == "max_nodes" ? "nodes" : field.substr(8);
    throw InputError(field, e.value(), e.rule());
  }
  (void)validate(sc.scenario);
  nlohmann::json j = interruptible(
      [&](const StopCondition& stop) { return map_to_json(compute_map(sc.scenario, s, stop)); });
  return std::make_shared<PyResult>(std::move(j));
}

/// A method's parameters, every one None by default but those given.
Parameters parameters(const char* function, std::size_t positional,
                      std::initializer_list<const char*> names,
                      std::initializer_list<Parameters::Parameter> others = {}) {
  std::vector<Parameters::Parameter> all;
  for (const char* name : names) all.push_back({name, "None"});
  all.insert(all.end(), others.begin(), others.end());
  return Parameters(function, positional, std::move(all));
}

/// A flag-like argument: None (the default) is False.
bool flag_argument(const char* name, const py::object& value) {
  return given(value) && bool_argument(name, value);
}

}  // namespace

void bind_methods(py::module_& m) {
  // Each method takes (*args, **kwargs), bound by its Parameters: an unknown keyword is named
  // with the method's keywords (pybind11 would dump its signature), and help() and
  // inspect.signature() show the signature the Parameters write into the docstring.
  py::options options;
  options.disable_function_signatures();
  static const Parameters value_parameters = parameters("value", 1, {"scenario"});
  m.def(
      "value",
      [](const py::args& args, const py::kwargs& kwargs) {
        return value_method(value_parameters.bind(args, kwargs)["scenario"]);
      },
      value_parameters
          .doc(
              "V of the initial state: the one-by-one policy in the best order (`sentinel value`).")
          .c_str());

  static const Parameters simulate_parameters =
      parameters("simulate", 2, {"scenario", "waypoints", "order", "evader_policies", "seed"},
                 {{"scenario_override", "False"}});
  m.def(
      "simulate",
      [](const py::args& args, const py::kwargs& kwargs) {
        const auto a = simulate_parameters.bind(args, kwargs);
        return simulate_method(a["scenario"], a["waypoints"], a["order"], a["evader_policies"],
                               a["seed"],
                               flag_argument("scenario_override", a["scenario_override"]));
      },
      simulate_parameters
          .doc("Flies waypoints (points, or a Result: its legs, order and scenario), then the "
               "one-by-one policy in `order` or the best one (`sentinel simulate`).")
          .c_str());

  static const Parameters plan_parameters =
      parameters("plan", 1,
                 {"scenario", "nodes", "time_budget", "seed", "min_spacing", "gamma", "epsilon",
                  "rewire", "connect_candidates", "rewire_lateness", "threads"},
                 {{"tree", "False"}, {"snapshots", "None"}, {"progress", "None"}});
  const py::object progress_type = m.attr("Progress");
  m.def(
      "plan",
      [progress_type](const py::args& args, const py::kwargs& kwargs) {
        const auto a = plan_parameters.bind(args, kwargs);
        const PlannerSettings settings = planner_settings(
            a["nodes"], a["time_budget"], a["seed"], a["min_spacing"], a["gamma"], a["epsilon"],
            a["rewire"], a["connect_candidates"], a["rewire_lateness"], a["threads"]);
        return plan_method(a["scenario"], settings, !given(a["nodes"]) && !given(a["time_budget"]),
                           flag_argument("tree", a["tree"]), a["snapshots"], a["progress"],
                           progress_type);
      },
      plan_parameters
          .doc("Plans with the anytime tree planner (`sentinel plan`); progress(p) is called with "
               "each improvement and every 0.1 s, and stops the run by returning False or by "
               "raising.")
          .c_str());

  static const Parameters optimize_parameters = parameters("optimize", 1, {"scenario"},
                                                           {{"init", "'plan'"},
                                                            {"nodes", "None"},
                                                            {"seed", "None"},
                                                            {"sharpness", "None"},
                                                            {"intervals", "None"},
                                                            {"mesh_tolerance", "None"},
                                                            {"max_refinements", "None"},
                                                            {"max_iterations", "None"},
                                                            {"time_budget", "None"}});
  m.def(
      "optimize",
      [](const py::args& args, const py::kwargs& kwargs) {
        const auto a = optimize_parameters.bind(args, kwargs);
        return optimize_method(a["scenario"], a["init"], a["nodes"], a["seed"], a["sharpness"],
                               a["intervals"], a["mesh_tolerance"], a["max_refinements"],
                               a["max_iterations"], a["time_budget"]);
      },
      optimize_parameters
          .doc(
              "Solves the game by collocation with Ipopt, from a plan or the straight chase, every "
              "solution re-simulated (`sentinel optimize`).")
          .c_str());

  static const Parameters run_parameters =
      parameters("run", 1,
                 {"scenario", "plan", "nodes", "seed", "replan_hz", "replan_budget", "replan_nodes",
                  "replan_background", "noise", "heading_noise", "latency", "dropout",
                  "control_rate", "evader_policies", "trials", "threads"});
  m.def(
      "run",
      [](const py::args& args, const py::kwargs& kwargs) {
        const auto a = run_parameters.bind(args, kwargs);
        return run_method({a["scenario"], a["plan"], a["nodes"], a["seed"], a["replan_hz"],
                           a["replan_budget"], a["replan_nodes"], a["replan_background"],
                           a["noise"], a["heading_noise"], a["latency"], a["dropout"],
                           a["control_rate"], a["evader_policies"], a["trials"], a["threads"]});
      },
      run_parameters
          .doc("Flies a plan with simulated robots under noisy motion capture, open loop or "
               "replanning, maybe as a Monte Carlo over noise seeds (`sentinel run`; the built-in "
               "robot case when no scenario is given).")
          .c_str());

  static const Parameters map_parameters = parameters("map", 1, {"scenario"},
                                                      {{"vary", "'pursuer'"},
                                                       {"grid", "41"},
                                                       {"method", "'value'"},
                                                       {"nodes", "None"},
                                                       {"time_budget", "None"},
                                                       {"seed", "None"},
                                                       {"threads", "None"}});
  m.def(
      "map",
      [](const py::args& args, const py::kwargs& kwargs) {
        const auto a = map_parameters.bind(args, kwargs);
        return map_method(a["scenario"], a["vary"], a["grid"], a["method"], a["nodes"],
                          a["time_budget"], a["seed"], a["threads"]);
      },
      map_parameters
          .doc("A capture-feasibility map over a grid of starts or of k and r (`sentinel map`).")
          .c_str());
}

}  // namespace sentinel::python
