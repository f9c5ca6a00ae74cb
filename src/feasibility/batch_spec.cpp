// Batch specs: the cases of a sweep, read from YAML or JSON.
#include <filesystem>
#include <random>

#include "sentinel/batch.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/result_reader.hpp"
#include "sentinel/yaml_fields.hpp"

namespace sentinel {
using namespace yaml_fields;

namespace {

constexpr std::size_t kMaxCases = 10'000'000;

std::size_t read_count(const YAML::Node& node, const std::string& path, std::size_t low,
                       std::size_t high) {
  const double x = read_number(node, path);
  if (!(x >= static_cast<double>(low) && x <= static_cast<double>(high)) || x != std::floor(x))
    throw InputError(
        path, describe(node),
        "must be a whole number from " + std::to_string(low) + " to " + std::to_string(high));
  return static_cast<std::size_t>(x);
}

nlohmann::json to_json(const YAML::Node& node) {
  // For the header only: the spec as the user wrote it, every scalar kept as text or number.
  if (node.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& e : node) j[e.first.Scalar()] = to_json(e.second);
    return j;
  }
  if (node.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& e : node) j.push_back(to_json(e));
    return j;
  }
  if (node.IsScalar()) {
    const std::string& text = node.Scalar();
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (!text.empty() && end == text.c_str() + text.size() && node.Tag() != "!")
      return nlohmann::json(x);
    return text;
  }
  return nullptr;
}

}  // namespace

BatchSpec parse_batch_spec(const std::string& text, const std::string& source,
                           const std::string& base_directory) {
  const YAML::Node root = parse_yaml(text, source);
  if (!root.IsMap())
    throw InputError::plain(source, "must be a mapping (scenarios, vary, methods)");
  check_keys(root, "", {"scenarios", "vary", "random", "methods"});
  BatchSpec spec;
  spec.source = to_json(root);

  if (const YAML::Node list = root["scenarios"]; list.IsDefined()) {
    if (!list.IsSequence() || list.size() == 0)
      throw InputError("scenarios", describe(list), "must be a non-empty list of scenario files");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string field = "scenarios[" + std::to_string(i) + "]";
      if (!list[i].IsScalar()) throw InputError(field, describe(list[i]), "must be a file name");
      const std::string name = list[i].Scalar();
      const std::filesystem::path path = std::filesystem::path(name).is_absolute()
                                             ? std::filesystem::path(name)
                                             : std::filesystem::path(base_directory) / name;
      try {
        spec.scenarios.push_back({name, path.string(), load_scenario(path.string())});
      } catch (const InputError& e) {
        // The spec may name many files: say which one is bad (keeping a plain message plain).
        const std::string where = " (in " + field + " = " + name + " of " + source + ")";
        if (e.value().empty()) throw InputError::plain(e.field(), e.rule() + where);
        throw InputError(e.field(), e.value(), e.rule() + where);
      }
    }
  } else {
    spec.scenarios.push_back({"built-in", "", default_scenario()});
  }

  if (const YAML::Node vary = root["vary"]; vary.IsDefined()) {
    if (!vary.IsMap() || vary.size() == 0)
      throw InputError("vary", describe(vary),
                       "must map k, r and/or turn_radius to {from, to, steps}");
    check_keys(vary, "vary", {"k", "r", "turn_radius"});
    for (const char* name : {"k", "r", "turn_radius"}) {
      const YAML::Node range = vary[name];
      if (!range.IsDefined()) continue;
      const std::string path = std::string("vary.") + name;
      if (!range.IsMap()) throw InputError(path, describe(range), "must be {from, to, steps}");
      check_keys(range, path, {"from", "to", "steps"});
      ParameterRange p;
      p.name = *parameter_named(name);
      p.from = read_number(range["from"], path + ".from");
      p.to = read_number(range["to"], path + ".to");
      check_parameter_range(p, path, path + ".from");
      spec.parameters.push_back(p);
      spec.steps.push_back(
          range["steps"].IsDefined() ? read_count(range["steps"], path + ".steps", 2, 100'000) : 0);
    }
  }
  if (const YAML::Node random = root["random"]; random.IsDefined()) {
    if (!random.IsMap()) throw InputError("random", describe(random), "must be {samples, seed}");
    check_keys(random, "random", {"samples", "seed"});
    if (spec.parameters.empty())
      throw InputError("random", describe(random), "samples the ranges of vary: give vary too");
    spec.samples = read_count(random["samples"], "random.samples", 1, kMaxCases);
    // The points are drawn from the ranges: a grid's step count would be ignored.
    for (std::size_t j = 0; j < spec.parameters.size(); ++j)
      if (spec.steps[j] != 0)
        throw InputError(
            std::string("vary.") + parameter_symbol(spec.parameters[j].name) + ".steps",
            std::to_string(spec.steps[j]),
            "has no effect with random: (its points are drawn from the range); "
            "drop steps, or drop random: for a grid");
    spec.sample_seed =
        random["seed"].IsDefined() ? read_count(random["seed"], "random.seed", 0, 1ull << 53) : 1;
  }
  // The points: the grid's product (first parameter slowest), or seeded uniform samples.
  if (spec.parameters.empty()) {
    spec.points.push_back({});
  } else if (spec.samples > 0) {
    std::mt19937_64 rng(spec.sample_seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::size_t j = 0; j < spec.samples; ++j) {
      std::vector<double> point;
      for (const ParameterRange& p : spec.parameters)
        point.push_back(p.from + (p.to - p.from) * unit(rng));
      spec.points.push_back(point);
    }
  } else {
    std::size_t count = 1;
    for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
      if (spec.steps[j] == 0)
        throw InputError(
            std::string("vary.") + parameter_symbol(spec.parameters[j].name) + ".steps", "missing",
            "is required for a grid (or give random: {samples})");
      count *= spec.steps[j];
    }
    if (count > kMaxCases) throw InputError("vary", std::to_string(count), "is too many points");
    for (std::size_t k = 0; k < count; ++k) {
      std::vector<double> point;
      std::size_t rest = k;
      for (std::size_t j = spec.parameters.size(); j-- > 0;) {
        const std::size_t i = rest % spec.steps[j];
        rest /= spec.steps[j];
        const ParameterRange& p = spec.parameters[j];
        point.insert(point.begin(),
                     p.from + (p.to - p.from) * static_cast<double>(i) / (spec.steps[j] - 1));
      }
      spec.points.push_back(point);
    }
  }
  // Every point must make a game of every scenario (a turn radius needs a heading, and a size):
  // the smallest positive turn radius tried decides, checked once per scenario rather than
  // once per point (up to 10^7 of them).
  for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
    if (spec.parameters[j].name != ParameterRange::Name::turn_radius) continue;
    double smallest = 0.0;
    for (const std::vector<double>& point : spec.points)
      if (point[j] > 0.0 && (smallest == 0.0 || point[j] < smallest)) smallest = point[j];
    for (const BatchSpec::Source& source : spec.scenarios) try {
        check_parameter_value(source.scenario, spec.parameters[j].name, smallest,
                              "vary.turn_radius");
      } catch (const InputError& e) {
        throw InputError(e.field(), e.value(), e.rule() + " (scenario " + source.name + ")");
      }
  }

  const YAML::Node methods = root["methods"];
  if (!methods.IsDefined()) {
    spec.methods.push_back({});
  } else {
    if (!methods.IsSequence() || methods.size() == 0)
      throw InputError("methods", describe(methods), "must be a non-empty list of value or plan");
    for (std::size_t i = 0; i < methods.size(); ++i) {
      const std::string path = "methods[" + std::to_string(i) + "]";
      const YAML::Node m = methods[i];
      BatchMethod method;
      if (m.IsScalar() && m.Scalar() == "value") {
        method.method = MapMethod::value;
      } else if (m.IsScalar() && m.Scalar() == "plan") {
        method.method = MapMethod::plan;
      } else if (m.IsMap() && m.size() == 1 && m["plan"].IsDefined()) {
        method.method = MapMethod::plan;
        const YAML::Node plan = m["plan"];
        if (!plan.IsMap())
          throw InputError(path + ".plan", describe(plan), "must be {nodes, seed}");
        check_keys(plan, path + ".plan", {"nodes", "seed"});
        if (plan["nodes"].IsDefined())
          method.nodes = read_count(plan["nodes"], path + ".plan.nodes", 1, 10'000'000);
        if (plan["seed"].IsDefined())
          method.seed = read_count(plan["seed"], path + ".plan.seed", 0, 1ull << 53);
      } else {
        throw InputError(path, describe(m), "must be value, plan, or {plan: {nodes, seed}}");
      }
      spec.methods.push_back(method);
    }
  }
  if (spec.case_count() > kMaxCases)
    throw InputError::plain(source, "describes " + std::to_string(spec.case_count()) +
                                        " cases; at most " + std::to_string(kMaxCases));
  return spec;
}

nlohmann::json run_batch_case(const BatchSpec& spec, std::size_t index, const StopCondition& stop) {
  const std::size_t m = spec.methods.size(), p = spec.points.size();
  const std::size_t method_index = index % m, point_index = (index / m) % p,
                    scenario_index = index / (m * p);
  const BatchSpec::Source& source = spec.scenarios.at(scenario_index);
  const BatchMethod& method = spec.methods[method_index];
  Scenario sc = source.scenario;
  nlohmann::json parameters = nlohmann::json::object();
  for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
    const double value = spec.points[point_index][j];
    apply_parameter(sc, spec.parameters[j].name, value);
    parameters[parameter_symbol(spec.parameters[j].name)] = value;
  }
  nlohmann::json line = {{"case", index},
                         {"scenario", source.name},
                         {"parameters", parameters},
                         {"method", method.method == MapMethod::value ? "value" : "plan"}};
  if (method.method == MapMethod::plan) {
    line["nodes"] = method.nodes;
    line["seed"] = method.seed;
  }
  try {
    (void)validate(sc);
  } catch (const InputError& e) {
    // A setting outside the model (an evader already within the capture radius): recorded,
    // not fatal, so that one case does not stop a sweep.
    line["value"] = nullptr;
    line["invalid"] = e.what();
    return line;
  }
  PlannerSettings settings;
  settings.max_nodes = method.nodes;
  settings.seed = method.seed;
  const Result result = solve_game(sc, method.method, settings, stop);
  line["value"] = outcome_to_json(result.value());
  line["order"] = result.order();
  // An escape the clock made, not the evader: said on the line (docs/maps.md, "Sweeps").
  if (const int time_limited = evaders_free_at_time_limit(result.flight); time_limited > 0)
    line["time_limited"] = time_limited;
  return line;
}

std::vector<std::size_t> owned_cases(std::size_t count, const std::optional<BatchShard>& shard) {
  std::vector<std::size_t> cases;
  for (std::size_t i = shard ? shard->index : 0; i < count; i += shard ? shard->count : 1)
    cases.push_back(i);
  return cases;
}

nlohmann::json batch_header(const BatchSpec& spec, const std::optional<BatchShard>& shard) {
  nlohmann::json scenarios = nlohmann::json::array();
  for (const BatchSpec::Source& s : spec.scenarios)
    scenarios.push_back(scenario_to_json(s.scenario));
  return {{"format", kJsonFormat},
          {"kind", "batch"},
          {"spec", spec.source},
          {"scenarios", scenarios},
          {"cases", spec.case_count()},
          {"shard", shard ? nlohmann::json::array({shard->index, shard->count}) : nullptr}};
}

/// A whole line that is not the result line Sentinel writes (the fields that resume, merge and
/// the summary read) is bad input naming its line, not an internal error.
BatchLine read_batch_line(const nlohmann::json& j, const std::string& field, std::string text) {
  const auto bad = [&](const std::string& rule) {
    throw InputError(field, j.dump().substr(0, 60), rule);
  };
  if (!j.is_object()) bad("must be a result object, as a sweep writes one per line");
  if (!j.contains("case") || !j["case"].is_number_unsigned()) bad("must have a \"case\" index");
  if (!j.contains("method") || !j["method"].is_string()) bad("must name its \"method\"");
  BatchLine line;
  line.case_index = j["case"].get<std::size_t>();
  line.method = j["method"].get<std::string>();
  if (line.method == "plan") {
    if (!(j.contains("nodes") && j["nodes"].is_number_unsigned() && j.contains("seed") &&
          j["seed"].is_number_unsigned()))
      bad("a plan's line must have its \"nodes\" and \"seed\"");
    line.nodes = j["nodes"].get<std::size_t>();
    line.seed = j["seed"].get<std::uint64_t>();
  }
  if (!j.contains("value")) bad("must have a \"value\" (null when the case failed)");
  const nlohmann::json& v = j["value"];
  if (!v.is_null() &&
      !(v.is_object() && v.contains("escapes") && v["escapes"].is_number_unsigned() &&
        v.contains("distance") && (v["distance"].is_null() || v["distance"].is_number())))
    bad("\"value\" must be null or {\"escapes\": n, \"distance\": metres or null}");
  if (!v.is_null()) {
    Outcome o;
    o.escapes = v["escapes"].get<int>();
    if (!v["distance"].is_null()) o.distance = v["distance"].get<double>();
    line.value = o;
  }
  if (j.contains("time_limited")) {
    if (!j["time_limited"].is_number_unsigned()) bad("\"time_limited\" must be a count");
    line.time_limited = j["time_limited"].get<int>();
  }
  line.text = std::move(text);
  return line;
}

BatchResults read_batch_results(const std::string& text, const std::string& source) {
  BatchResults file;
  std::size_t start = 0;
  bool first = true;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    std::string line = text.substr(start, end - start);
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) break;  // a torn write: everything from here is redone
    if (first) {
      check_json_format(j, source);
      if (j.value("kind", "") != "batch")
        throw InputError::plain(source, "is not a batch results file");
      if (!j.contains("cases") || !j["cases"].is_number_unsigned() || !j.contains("shard") ||
          !(j["shard"].is_null() ||
            (j["shard"].is_array() && j["shard"].size() == 2 &&
             j["shard"][0].is_number_unsigned() && j["shard"][1].is_number_unsigned() &&
             j["shard"][0] < j["shard"][1])))
        throw InputError::plain(source, "has a header that is not a batch header");
      file.header = j;
      file.cases = j["cases"].get<std::size_t>();
      if (j["shard"].is_array())
        file.shard = BatchShard{j["shard"][0].get<std::size_t>(), j["shard"][1].get<std::size_t>()};
      first = false;
    } else {
      file.lines.push_back(read_batch_line(
          j, source + " line " + std::to_string(file.lines.size() + 2), std::move(line)));
    }
    file.valid_bytes = end + 1;
  }
  if (first) throw InputError::plain(source, "has no header line");
  return file;
}

}  // namespace sentinel
