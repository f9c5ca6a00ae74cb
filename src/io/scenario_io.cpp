// Scenario files: one schema, read from YAML or JSON (JSON is a subset of YAML).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/json_reader.hpp"
#include "sentinel/yaml_fields.hpp"

namespace sentinel {
using namespace yaml_fields;

std::string lowercase_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

Scenario parse_scenario(const std::string& text, const std::string& source) {
  // strict JSON: what YAML forgives (a trailing comma) other JSON tools refuse
  if (lowercase_extension(source) == ".json") (void)parse_json_text(text, source);
  const YAML::Node root = parse_yaml(text, source);
  if (!root.IsMap())
    throw InputError::plain(source, "must be a mapping with arena, pursuer and evaders");
  // A result is a document Sentinel wrote (format and kind): refuse it as that, not by its
  // first unknown key (which would print the whole of it).
  if (root["format"].IsDefined() || (root["kind"].IsDefined() && root["scenario"].IsDefined())) {
    const YAML::Node kind = root["kind"];
    throw InputError::plain(
        source, std::string(kResultNotScenario) +
                    (kind.IsScalar() ? " (kind " + kind.Scalar() + ")" : std::string()) +
                    ", not a scenario; its scenario is the one under \"scenario\" in it");
  }
  // "closed_loop" is read by `sentinel run` (read_closed_loop_settings, docs/closed-loop.md).
  check_keys(root, "", {"arena", "safe_house", "pursuer", "evaders", "simulation", "closed_loop"});

  Scenario sc;
  const YAML::Node arena = require_map(root, "arena", "arena");
  check_keys(arena, "arena", {"width", "height"});
  sc.arena.width = read_number(arena["width"], "arena.width");
  sc.arena.height = read_number(arena["height"], "arena.height");

  // Left out: a half-disk on the right edge, radius W/4 (the thesis' 1.25 m for 5 m).
  sc.safe_house.center = {sc.arena.width, 0.5 * sc.arena.height};
  sc.safe_house.radius = 0.25 * sc.arena.width;
  if (root["safe_house"].IsDefined()) {
    const YAML::Node safe = require_map(root, "safe_house", "safe_house");
    check_keys(safe, "safe_house", {"center", "radius"});
    if (safe["center"].IsDefined())
      sc.safe_house.center = read_point(safe["center"], "safe_house.center");
    sc.safe_house.radius =
        read_number_or(safe, "radius", "safe_house.radius", sc.safe_house.radius);
  }

  const YAML::Node pursuer = require_map(root, "pursuer", "pursuer");
  check_keys(pursuer, "pursuer", {"position", "speed", "capture_radius", "heading", "turn_radius"});
  sc.pursuer.position = read_point(pursuer["position"], "pursuer.position");
  sc.pursuer.speed = read_number(pursuer["speed"], "pursuer.speed");
  sc.pursuer.capture_radius =
      read_number_or(pursuer, "capture_radius", "pursuer.capture_radius", 0.0);
  if (pursuer["heading"].IsDefined())
    sc.pursuer.heading = read_number(pursuer["heading"], "pursuer.heading");
  if (pursuer["turn_radius"].IsDefined())
    sc.pursuer.turn_radius = read_number(pursuer["turn_radius"], "pursuer.turn_radius");

  const YAML::Node evaders = require_map(root, "evaders", "evaders");
  check_keys(evaders, "evaders", {"speed", "speeds", "positions"});
  // One common speed, or one per evader (docs/model.md §1): exactly one of the two.
  if (evaders["speed"].IsDefined() == evaders["speeds"].IsDefined())
    throw InputError("evaders.speed",
                     evaders["speed"].IsDefined() ? describe(evaders["speed"]) : "missing",
                     "give either evaders.speed (every evader's) or evaders.speeds (one per "
                     "evader), not both");
  if (evaders["speed"].IsDefined()) {
    sc.evaders.speed = read_number(evaders["speed"], "evaders.speed");
  } else {
    const YAML::Node speeds = evaders["speeds"];
    if (!speeds.IsSequence() || speeds.size() == 0)
      throw InputError("evaders.speeds", describe(speeds),
                       "must be a list of speeds (m/s), one per evader");
    for (std::size_t i = 0; i < speeds.size(); ++i)
      sc.evaders.speeds.push_back(
          read_number(speeds[i], "evaders.speeds[" + std::to_string(i) + "]"));
    // `speed` reads as the fastest evader's where one speed stands for all (k of a map).
    sc.evaders.speed = sc.evaders.max_speed();
  }
  const YAML::Node positions = evaders["positions"];
  if (!positions.IsDefined()) throw InputError("evaders.positions", "missing", "is required");
  if (!positions.IsSequence())
    throw InputError("evaders.positions", describe(positions), "must be a list of points [x, y]");
  for (std::size_t i = 0; i < positions.size(); ++i)
    sc.evaders.positions.push_back(
        read_point(positions[i], "evaders.positions[" + std::to_string(i) + "]"));

  // Left out, the step and the time limit follow the scenario's own scale
  // (automatic_time_step, automatic_time_limit), once the quantities they are made of have
  // passed their own rules.
  bool step_given = false, limit_given = false;
  if (root["simulation"].IsDefined()) {
    const YAML::Node sim = require_map(root, "simulation", "simulation");
    check_keys(sim, "simulation", {"time_step", "time_limit"});
    step_given = sim["time_step"].IsDefined();
    limit_given = sim["time_limit"].IsDefined();
    sc.simulation.time_step =
        read_number_or(sim, "time_step", "simulation.time_step", sc.simulation.time_step);
    sc.simulation.time_limit =
        read_number_or(sim, "time_limit", "simulation.time_limit", sc.simulation.time_limit);
  }
  if (!step_given || !limit_given) {
    Scenario probe = sc;  // validate everything else first: what is derived is made of it
    if (!limit_given) probe.simulation.time_limit = step_given ? sc.simulation.time_step : 1.0;
    if (!step_given) {
      probe.simulation.time_step = std::min(1e-3, probe.simulation.time_limit);
      if (!(probe.simulation.time_limit > 0.0)) probe.simulation.time_step = 1e-3;
    }
    validate(probe);
    if (!limit_given) sc.simulation.time_limit = automatic_time_limit(sc);
    if (!step_given) sc.simulation.time_step = automatic_time_step(sc);
  }
  validate(sc);
  return sc;
}

std::string read_text_file(const std::string& path, const std::string& field,
                           std::size_t max_bytes) {
  const auto too_large = [&](const std::string& size) {
    return InputError(
        field, path,
        "is too large (" + size + "): at most " + std::to_string(max_bytes >> 20) + " MiB is read");
  };
  // Read in pieces, stopping one piece past the limit: standard input has no size up front,
  // and a file may grow while it is read.
  const auto read_bounded = [&](std::istream& in, std::string& text) {
    char piece[1 << 16];
    while (in.read(piece, sizeof piece) || in.gcount() > 0) {
      text.append(piece, static_cast<std::size_t>(in.gcount()));
      if (text.size() > max_bytes) throw too_large("more than that");
    }
  };
  std::string text;
  if (path == "-") {
    read_bounded(std::cin, text);
    return text;
  }
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw InputError(field, path, "cannot be read: it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(
        field, path,
        std::string("cannot be read: ") + (errno ? std::strerror(errno) : "cannot open the file"));
  // A regular file too large is refused before any of it is read.
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > max_bytes) throw too_large(std::to_string(size) + " bytes");
  if (!error) text.reserve(static_cast<std::size_t>(size));
  read_bounded(in, text);
  return text;
}

void check_writable_path(const std::string& field, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code error;
  if (target.filename().empty() || fs::is_directory(target, error))
    throw InputError(field, path, "is a directory; name a file");
  const fs::path directory = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(directory, error))
    throw InputError(
        field, path,
        "cannot be written: " + (fs::exists(directory, error)
                                     ? directory.string() + " is not a directory"
                                     : "directory " + directory.string() + " does not exist"));
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario(read_text_file(path, "scenario file", kMaxScenarioBytes), path);
}

nlohmann::json scenario_to_json(const Scenario& sc) {
  auto point = [](const Vec2& x) { return nlohmann::json::array({x.x(), x.y()}); };
  nlohmann::json positions = nlohmann::json::array();
  for (const Vec2& e : sc.evaders.positions) positions.push_back(point(e));
  nlohmann::json pursuer = {{"position", point(sc.pursuer.position)},
                            {"speed", sc.pursuer.speed},
                            {"capture_radius", sc.pursuer.capture_radius}};
  // Written only when given, so that a point pursuer's documents are what they always were.
  if (sc.pursuer.heading) pursuer["heading"] = *sc.pursuer.heading;
  if (sc.pursuer.turn_radius) pursuer["turn_radius"] = *sc.pursuer.turn_radius;
  return {
      {"arena", {{"width", sc.arena.width}, {"height", sc.arena.height}}},
      {"safe_house", {{"center", point(sc.safe_house.center)}, {"radius", sc.safe_house.radius}}},
      {"pursuer", pursuer},
      {"evaders", sc.evaders.speeds.empty()
                      ? nlohmann::json{{"speed", sc.evaders.speed}, {"positions", positions}}
                      : nlohmann::json{{"speeds", sc.evaders.speeds}, {"positions", positions}}},
      {"simulation",
       {{"time_step", sc.simulation.time_step}, {"time_limit", sc.simulation.time_limit}}},
  };
}

}  // namespace sentinel
