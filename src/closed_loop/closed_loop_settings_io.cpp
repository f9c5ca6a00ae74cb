// The scenario file's optional "closed_loop" section (docs/closed-loop.md "Settings"), read
// field by field like the rest of the scenario: unknown keys and bad values are named.
#include <limits>

#include "sentinel/closed_loop.hpp"
#include "sentinel/yaml_fields.hpp"

namespace sentinel {
namespace {

/// A YAML true or false; InputError naming `path` otherwise.
bool read_flag(const YAML::Node& node, const std::string& path, const std::string& allowed) {
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  if (text != "true" && text != "false")
    throw InputError(path, yaml_fields::describe(node), "must be " + allowed);
  return text == "true";
}

}  // namespace

namespace {

using namespace yaml_fields;

void read_robot(const YAML::Node& parent, const char* key, const std::string& path,
                RobotLimits& robot) {
  if (!parent[key].IsDefined()) return;
  const YAML::Node node = require_map(parent, key, path);
  check_keys(
      node, path,
      {"diameter", "max_speed", "max_turn_rate", "max_acceleration", "max_turn_acceleration"});
  robot.diameter = read_number_or(node, "diameter", path + ".diameter", robot.diameter);
  robot.max_speed = read_number_or(node, "max_speed", path + ".max_speed", robot.max_speed);
  robot.max_turn_rate =
      read_number_or(node, "max_turn_rate", path + ".max_turn_rate", robot.max_turn_rate);
  robot.max_acceleration =
      read_number_or(node, "max_acceleration", path + ".max_acceleration", robot.max_acceleration);
  robot.max_turn_acceleration = read_number_or(
      node, "max_turn_acceleration", path + ".max_turn_acceleration", robot.max_turn_acceleration);
}

std::size_t read_count(const YAML::Node& node, const std::string& path) {
  const double value = read_number(node, path);
  if (!(value >= 0.0 && value <= 1e7 &&
        value == static_cast<double>(static_cast<std::size_t>(value))))
    throw InputError(path, describe(node), "must be a whole number >= 0 and <= 10000000");
  return static_cast<std::size_t>(value);
}

}  // namespace

ClosedLoopSettings read_closed_loop_settings(const std::string& text, const std::string& source) {
  ClosedLoopSettings s;
  const YAML::Node root = parse_yaml(text, source);
  if (!root.IsMap() || !root["closed_loop"].IsDefined()) return s;
  const std::string base = "closed_loop";
  const YAML::Node node = require_map(root, "closed_loop", base);
  check_keys(node, base,
             {"control_rate", "motion_capture", "kalman", "pursuer_robot", "evader_robot",
              "k_alpha", "k_beta", "arrival_radius", "replan", "evader_policies", "real_time"});
  s.control_rate = read_number_or(node, "control_rate", base + ".control_rate", s.control_rate);
  if (node["motion_capture"].IsDefined()) {
    const std::string path = base + ".motion_capture";
    const YAML::Node m = require_map(node, "motion_capture", path);
    check_keys(m, path, {"rate", "position_noise", "heading_noise", "latency", "dropout"});
    MotionCaptureSettings& c = s.motion_capture;
    c.rate = read_number_or(m, "rate", path + ".rate", c.rate);
    c.position_noise =
        read_number_or(m, "position_noise", path + ".position_noise", c.position_noise);
    c.heading_noise = read_number_or(m, "heading_noise", path + ".heading_noise", c.heading_noise);
    c.latency = read_number_or(m, "latency", path + ".latency", c.latency);
    c.dropout = read_number_or(m, "dropout", path + ".dropout", c.dropout);
  }
  if (node["kalman"].IsDefined()) {
    const std::string path = base + ".kalman";
    const YAML::Node k = require_map(node, "kalman", path);
    check_keys(k, path, {"process_noise", "measurement_noise"});
    s.kalman.process_noise =
        read_number_or(k, "process_noise", path + ".process_noise", s.kalman.process_noise);
    s.kalman.measurement_noise = read_number_or(k, "measurement_noise", path + ".measurement_noise",
                                                s.kalman.measurement_noise);
  }
  read_robot(node, "pursuer_robot", base + ".pursuer_robot", s.pursuer_robot);
  read_robot(node, "evader_robot", base + ".evader_robot", s.evader_robot);
  s.k_alpha = read_number_or(node, "k_alpha", base + ".k_alpha", s.k_alpha);
  s.k_beta = read_number_or(node, "k_beta", base + ".k_beta", s.k_beta);
  s.arrival_radius =
      read_number_or(node, "arrival_radius", base + ".arrival_radius", s.arrival_radius);
  if (node["replan"].IsDefined()) {
    const std::string path = base + ".replan";
    const YAML::Node r = require_map(node, "replan", path);
    check_keys(r, path, {"rate", "budget", "nodes", "background"});
    s.replan.rate = read_number_or(r, "rate", path + ".rate", s.replan.rate);
    s.replan.budget = read_number_or(r, "budget", path + ".budget", s.replan.budget);
    if (r["nodes"].IsDefined()) s.replan.nodes = read_count(r["nodes"], path + ".nodes");
    if (r["background"].IsDefined())
      s.replan.background = read_flag(r["background"], path + ".background",
                                      "true (plan on a thread of its own) or false");
  }
  if (node["real_time"].IsDefined())
    s.real_time = read_flag(node["real_time"], base + ".real_time",
                            "true (pace the loop to the wall clock) or false");
  if (node["evader_policies"].IsDefined()) {
    const std::string path = base + ".evader_policies";
    const YAML::Node list = node["evader_policies"];
    if (!list.IsSequence())
      throw InputError(path, describe(list), "must be a list of \"I=KIND[:PARAMETERS]\" texts");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string field = path + "[" + std::to_string(k) + "]";
      if (!list[k].IsScalar()) throw InputError(field, describe(list[k]), "must be a text");
      const auto [evader, policy] = parse_evader_policy(list[k].Scalar(), field);
      s.evader_policies.push_back({evader, policy, field});
    }
  }
  return s;
}

std::optional<ClosedLoopSettings> read_closed_loop_section(const std::string& text,
                                                           const std::string& source) {
  const YAML::Node root = parse_yaml(text, source);
  if (!root.IsMap() || !root["closed_loop"].IsDefined()) return std::nullopt;
  return read_closed_loop_settings(text, source);
}

}  // namespace sentinel
