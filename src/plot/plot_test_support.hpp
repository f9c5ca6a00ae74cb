// Inputs and checks shared by the plot module's tests: real results played by the library
// (the same JSON `sentinel value|simulate --json` writes), trees, progress and snapshots
// made by hand in the format plan_to_json writes (docs/json.md "plan"), and well-formedness
// checks of the written files.
#pragma once

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "sentinel/flight.hpp"
#include "sentinel/io.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel::plot_test {

/// Scenarios with one, two and three evaders; the third one lets an evader escape, so that
/// escape marks are drawn too.
inline Scenario scenario_with(std::size_t evaders) {
  switch (evaders) {
    case 1:
      return parse_scenario(R"({"arena": {"width": 5, "height": 5},
        "pursuer": {"position": [3.5, 2.5], "speed": 1.5},
        "evaders": {"speed": 1.0, "positions": [[0.0, 3.0]]}})");
    case 2:
      return default_scenario();
    default:
      return parse_scenario(R"({"arena": {"width": 5, "height": 5},
        "pursuer": {"position": [1.0, 4.5], "speed": 1.6, "capture_radius": 0.2},
        "evaders": {"speed": 1.0, "positions": [[0.0, 4.0], [0.0, 1.5], [2.5, 0.0]]}})");
  }
}

/// `flight` as a result document of `kind`, with the path it flew.
inline nlohmann::json flight_json(const Scenario& scenario, const PursuerPath& path,
                                  const std::string& kind = "value") {
  Result result;
  result.method = path.legs.empty() ? "policy" : "file";
  result.legs = path.legs;
  result.flight = fly(scenario, path);
  return result_to_json(scenario, result, kind);
}

/// A plan made by the library, with waypoints, as `sentinel simulate --json` writes it.
inline nlohmann::json played_result(std::size_t evaders) {
  const Scenario scenario = scenario_with(evaders);
  const std::vector<Vec2> waypoints = {{3.0, 3.0}, {2.5, 2.5}};
  return flight_json(scenario, PursuerPath(waypoints), "simulation");
}

/// What the run fixture's series says, so that tests can check the drawing against it.
struct RunFixture {
  /// The pursuer's Kalman speed estimate at time t: a ramp, unlike any true speed.
  static double pursuer_speed_estimate(double t) { return 0.05 + 0.02 * t; }
  static constexpr double kEvaderSpeedEstimate = 0.37;
  /// The samples (of series.t) flagged as the pursuer's stationary turn.
  static constexpr std::size_t kTurnFirst = 2, kTurnLast = 4;
};

/// A closed-loop run's result in the shape `sentinel run --json` writes ("kind": "run"), built
/// from a played plan: the flight is the played trajectory; "planned" is a two-sample straight
/// replay from each start to each end (so its distances are known and differ from the flown
/// ones); "series" samples the flight with the speed estimates of RunFixture and a stationary
/// turn over samples kTurnFirst..kTurnLast.
inline nlohmann::json run_result(std::size_t evaders = 2) {
  nlohmann::json result = played_result(evaders);
  result["kind"] = "run";
  const nlohmann::json& flown = result["trajectory"];
  const std::size_t samples = flown["t"].size();
  const auto ends = [](const nlohmann::json& path) {
    return nlohmann::json::array({path.front(), path.back()});
  };
  nlohmann::json planned_evaders = nlohmann::json::array();
  for (const auto& path : flown["evaders"]) planned_evaders.push_back(ends(path));
  result["planned"] = {{"order", result["order"]},
                       {"capture_order", result["capture_order"]},
                       {"value", result["value"]},
                       {"exact", nullptr},
                       {"captures", result["captures"]},
                       {"escape_events", result["escape_events"]},
                       {"trajectory",
                        {{"t", {flown["t"].front(), flown["t"].back()}},
                         {"pursuer", ends(flown["pursuer"])},
                         {"evaders", planned_evaders}}}};
  nlohmann::json pursuer = {{"heading", nlohmann::json::array()},
                            {"speed", nlohmann::json::array()},
                            {"estimate", flown["pursuer"]},
                            {"speed_estimate", nlohmann::json::array()},
                            {"stationary_turn", nlohmann::json::array()}};
  for (std::size_t i = 0; i < samples; ++i) {
    pursuer["heading"].push_back(0.0);
    pursuer["speed"].push_back(0.0);
    pursuer["speed_estimate"].push_back(
        RunFixture::pursuer_speed_estimate(flown["t"][i].get<double>()));
    pursuer["stationary_turn"].push_back(i >= RunFixture::kTurnFirst && i <= RunFixture::kTurnLast);
  }
  nlohmann::json series_evaders = nlohmann::json::array();
  for (const auto& path : flown["evaders"])
    series_evaders.push_back(
        {{"heading", std::vector<double>(samples, 0.0)},
         {"estimate", path},
         {"speed_estimate", std::vector<double>(samples, RunFixture::kEvaderSpeedEstimate)}});
  result["series"] = {{"t", flown["t"]}, {"pursuer", pursuer}, {"evaders", series_evaders}};
  result["stationary_turns"] = 1;
  return result;
}

/// A random tree in the planner's format: nodes sampled uniformly, each attached to its
/// nearest node, some spawning a capture (kind "spawn"), some rewired to a later node.
inline nlohmann::json synthetic_tree(const nlohmann::json& result, int node_count, unsigned seed) {
  const auto& scenario = result["scenario"];
  const double width = scenario["arena"]["width"], height = scenario["arena"]["height"];
  const int evaders = static_cast<int>(scenario["evaders"]["positions"].size());
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> x_of(0, width), y_of(0, height), unit(0, 1);
  struct Node {
    double x, y;
    int parent, first_parent;
    std::vector<int> captured;
    bool spawn;
  };
  std::vector<Node> nodes{
      {scenario["pursuer"]["position"][0], scenario["pursuer"]["position"][1], -1, -1, {}, false}};
  while (static_cast<int>(nodes.size()) < node_count) {
    const double x = x_of(random), y = y_of(random);
    int nearest = 0;
    double best = 1e300;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const double d = std::hypot(nodes[i].x - x, nodes[i].y - y);
      if (d < best) best = d, nearest = static_cast<int>(i);
    }
    Node node{x, y, nearest, nearest, nodes[static_cast<std::size_t>(nearest)].captured, false};
    if (static_cast<int>(node.captured.size()) + 1 < evaders && unit(random) < 0.12) {
      for (int e = 0; e < evaders; ++e)
        if (std::find(node.captured.begin(), node.captured.end(), e) == node.captured.end() &&
            unit(random) < 0.6) {
          node.captured.push_back(e);
          node.spawn = true;
          break;
        }
    }
    nodes.push_back(node);
  }
  // Rewiring: a node may end up the child of a later one (never of its own descendant).
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    if (unit(random) > 0.1) continue;
    const std::size_t later = i + 1 + static_cast<std::size_t>(unit(random) * 5);
    if (later >= nodes.size() || nodes[later].captured != nodes[i].captured) continue;
    bool descendant = false;
    for (int a = static_cast<int>(later); a >= 0; a = nodes[static_cast<std::size_t>(a)].parent)
      descendant = descendant || a == static_cast<int>(i);
    if (!descendant) nodes[i].parent = static_cast<int>(later);
  }
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Node& n = nodes[i];
    const char* kind = i == 0 ? "root" : n.spawn ? "spawn" : "sample";
    std::vector<int> captured = n.captured;
    std::sort(captured.begin(), captured.end());  // a set, written ascending
    out.push_back(
        {{"id", i},
         {"position", {n.x, n.y}},
         {"parent", n.parent},
         {"first_parent", n.first_parent},
         {"added", i},
         {"kind", kind},
         {"captured", captured},
         {"escaped", nlohmann::json::array()},
         {"value", {{"escapes", 0}, {"distance", 0.5 + 0.001 * static_cast<double>(i)}}}});
  }
  return {{"best", node_count / 2}, {"nodes", out}};
}

/// A planner-style result: the played plan, its tree, progress and snapshots.
inline nlohmann::json planner_result(std::size_t evaders, int node_count = 120) {
  nlohmann::json played = played_result(evaders);
  played["kind"] = "plan";
  nlohmann::json result = played;
  result["tree"] = synthetic_tree(result, node_count, 7);
  result["stats"]["nodes"] = node_count;
  result["stats"]["seconds"] = 1.25;
  nlohmann::json progress = nlohmann::json::array();
  progress.push_back({{"nodes", 1}, {"seconds", 0.0}, {"escapes", 1}, {"distance", nullptr}});
  progress.push_back({{"nodes", 9}, {"seconds", 0.05}, {"escapes", 1}, {"distance", 0.21}});
  const double final_distance =
      result["value"]["distance"].is_null() ? 0.4 : result["value"]["distance"].get<double>();
  for (int i = 1; i <= 8; ++i)
    progress.push_back({{"nodes", 15 * i},
                        {"seconds", 0.15 * i},
                        {"escapes", 0},
                        {"distance", final_distance - 0.3 / i}});
  result["progress"] = progress;
  nlohmann::json snapshots = nlohmann::json::array();
  for (int nodes : {node_count / 4, node_count / 2, node_count}) {
    // Each a plan of its own, with its tree; a snapshot records no progress of its own.
    nlohmann::json snapshot = played;
    snapshot["stats"]["nodes"] = nodes;
    snapshot["tree"] = synthetic_tree(result, nodes, 7);
    snapshot["progress"] = nlohmann::json::array();
    snapshots.push_back(snapshot);
  }
  result["snapshots"] = snapshots;
  return result;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Width and height from a PNG's IHDR chunk, or {-1, -1} when the file is not a PNG.
inline std::pair<long, long> png_size(const std::string& bytes) {
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  if (bytes.size() < 24 || bytes.compare(0, 8, signature) != 0 || bytes.compare(12, 4, "IHDR") != 0)
    return {-1, -1};
  auto be32 = [&](std::size_t at) {
    long v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

/// Checks XML well-formedness (what SVG needs of it): one root element, tags nested and
/// matched, attributes quoted and not repeated, only the five predefined and numeric entity
/// references, comments, CDATA, processing instructions and a DOCTYPE without an internal
/// subset. Returns "" when well formed, else what is wrong and where.
inline std::string xml_error(const std::string& text) {
  std::vector<std::string> open;
  bool root_seen = false;
  std::size_t i = 0;
  auto where = [&](std::size_t at) { return " at byte " + std::to_string(at); };
  auto is_name_start = [](char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':' ||
           static_cast<unsigned char>(c) >= 0x80;
  };
  auto is_name_char = [&](char c) {
    return is_name_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
  };
  auto read_name = [&](std::size_t& at) {
    const std::size_t start = at;
    if (at >= text.size() || !is_name_start(text[at])) return std::string();
    while (at < text.size() && is_name_char(text[at])) ++at;
    return text.substr(start, at - start);
  };
  auto check_references = [&](std::size_t from, std::size_t to) -> std::string {
    for (std::size_t at = from; at < to; ++at) {
      if (text[at] == '<') return "'<' in text or attribute" + where(at);
      if (text[at] != '&') continue;
      const std::size_t end = text.find(';', at);
      if (end == std::string::npos || end > to) return "unterminated entity reference" + where(at);
      const std::string name = text.substr(at + 1, end - at - 1);
      const bool numeric =
          name.size() > 1 && name[0] == '#' &&
          (name[1] == 'x' ? name.size() > 2 && name.find_first_not_of("0123456789abcdefABCDEF",
                                                                      2) == std::string::npos
                          : name.find_first_not_of("0123456789", 1) == std::string::npos);
      if (!numeric && name != "amp" && name != "lt" && name != "gt" && name != "quot" &&
          name != "apos")
        return "unknown entity &" + name + ";" + where(at);
      at = end;
    }
    return "";
  };
  while (i < text.size()) {
    if (text[i] != '<') {
      const std::size_t next = std::min(text.find('<', i), text.size());
      if (open.empty() && text.find_first_not_of(" \t\r\n", i) < next)
        return "text outside the root element" + where(i);
      if (std::string e = check_references(i, next); !e.empty()) return e;
      i = next;
      continue;
    }
    if (text.compare(i, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", i + 4);
      if (end == std::string::npos) return "unterminated comment" + where(i);
      i = end + 3;
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      if (open.empty()) return "CDATA outside the root element" + where(i);
      const std::size_t end = text.find("]]>", i + 9);
      if (end == std::string::npos) return "unterminated CDATA" + where(i);
      i = end + 3;
    } else if (text.compare(i, 2, "<?") == 0) {
      const std::size_t end = text.find("?>", i + 2);
      if (end == std::string::npos) return "unterminated processing instruction" + where(i);
      i = end + 2;
    } else if (text.compare(i, 9, "<!DOCTYPE") == 0) {
      const std::size_t end = text.find('>', i);
      if (end == std::string::npos || text.find('[', i) < end)
        return "unsupported DOCTYPE" + where(i);
      i = end + 1;
    } else if (text.compare(i, 2, "</") == 0) {
      std::size_t at = i + 2;
      const std::string name = read_name(at);
      while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
      if (name.empty() || at >= text.size() || text[at] != '>')
        return "malformed end tag" + where(i);
      if (open.empty() || open.back() != name)
        return "end tag </" + name + "> does not match <" + (open.empty() ? "" : open.back()) +
               ">" + where(i);
      open.pop_back();
      i = at + 1;
    } else {
      std::size_t at = i + 1;
      const std::string name = read_name(at);
      if (name.empty()) return "malformed start tag" + where(i);
      if (open.empty() && root_seen) return "second root element <" + name + ">" + where(i);
      std::vector<std::string> attributes;
      bool closed = false;
      while (true) {
        const std::size_t before = at;
        while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
        if (at >= text.size()) return "unterminated tag <" + name + ">" + where(i);
        if (text[at] == '>') {
          ++at;
          break;
        }
        if (text.compare(at, 2, "/>") == 0) {
          at += 2;
          closed = true;
          break;
        }
        if (at == before)
          return "attributes must be separated by space in <" + name + ">" + where(at);
        const std::string attribute = read_name(at);
        if (attribute.empty()) return "malformed attribute in <" + name + ">" + where(at);
        if (std::find(attributes.begin(), attributes.end(), attribute) != attributes.end())
          return "repeated attribute " + attribute + where(at);
        attributes.push_back(attribute);
        while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
        if (at >= text.size() || text[at] != '=')
          return "attribute " + attribute + " has no value" + where(at);
        ++at;
        while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
        if (at >= text.size() || (text[at] != '"' && text[at] != '\''))
          return "attribute " + attribute + " is not quoted" + where(at);
        const std::size_t end = text.find(text[at], at + 1);
        if (end == std::string::npos) return "unterminated attribute " + attribute + where(at);
        if (std::string e = check_references(at + 1, end); !e.empty()) return e;
        at = end + 1;
      }
      root_seen = true;
      if (!closed) open.push_back(name);
      i = at;
    }
  }
  if (!open.empty()) return "element <" + open.back() + "> is never closed";
  if (!root_seen) return "no root element";
  return "";
}

/// Reads a PNG back into an image surface (the caller destroys it).
inline cairo_surface_t* load_png(const std::string& path) {
  return cairo_image_surface_create_from_png(path.c_str());
}

struct Pixel {
  int r = 0, g = 0, b = 0;
};

/// The colour at (x, y) of an ARGB32/RGB24 image surface (premultiplied alpha undone; the
/// figures are opaque anyway).
inline Pixel pixel_at(cairo_surface_t* image, int x, int y) {
  cairo_surface_flush(image);
  const unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  std::uint32_t argb;
  std::memcpy(&argb, data + static_cast<std::ptrdiff_t>(y) * stride + 4 * x, 4);
  return {static_cast<int>((argb >> 16) & 0xff), static_cast<int>((argb >> 8) & 0xff),
          static_cast<int>(argb & 0xff)};
}

}  // namespace sentinel::plot_test
