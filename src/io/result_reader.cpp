// Results read back (sentinel/result_reader.hpp).
#include "sentinel/result_reader.hpp"

#include <algorithm>
#include <cmath>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/result_json.hpp"

namespace sentinel {
namespace {

/// Evader indices of a document without a scenario are only bounded by the largest game.
constexpr long long kAnyEvader = 1'000'000;

long long evader_limit(const ResultDocument& doc) {
  return doc.scenario ? static_cast<long long>(doc.scenario->evader_count()) - 1 : kAnyEvader;
}

std::vector<double> read_times(const JsonField& t) {
  std::vector<double> times;
  if (t.size() == 0) t.fail("must hold at least one sample");
  times.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double time = t.at(i).number();
    if (i > 0 && time < times.back()) t.at(i).fail("must not be earlier than the sample before");
    times.push_back(time);
  }
  return times;
}

Trajectory read_trajectory(const JsonField& field, std::size_t evader_count) {
  Trajectory out;
  const JsonField t = field.at("t");
  out.t = read_times(t);
  const std::size_t samples = out.t.size();
  const JsonField pursuer = field.at("pursuer");
  if (pursuer.size() != samples)
    pursuer.fail("must have as many samples as " + t.path() + " (" + std::to_string(samples) + ")");
  out.pursuer = pursuer.points();
  if (field.has("heading")) {
    const JsonField heading = field.at("heading");
    if (heading.size() != samples)
      heading.fail("must have as many samples as " + t.path() + " (" + std::to_string(samples) +
                   ")");
    for (std::size_t i = 0; i < samples; ++i) out.heading.push_back(heading.at(i).number());
  }
  const JsonField evaders = field.at("evaders");
  if (evaders.size() != evader_count)
    evaders.fail("must hold one path per evader of scenario.evaders (" +
                 std::to_string(evader_count) + ")");
  for (std::size_t e = 0; e < evader_count; ++e) {
    const JsonField path = evaders.at(e);
    if (path.size() != samples)
      path.fail("must have as many samples as " + t.path() + " (" + std::to_string(samples) + ")");
    out.evaders.push_back(path.points());
  }
  return out;
}

std::vector<int> read_order(const JsonField& field, long long limit) {
  std::vector<int> order;
  for (std::size_t i = 0; i < field.size(); ++i)
    order.push_back(static_cast<int>(field.at(i).integer(0, limit)));
  return order;
}

Stats read_stats(const JsonField& field) {
  Stats stats;
  const std::string termination = field.at("termination").string();
  static const Termination kAll[] = {Termination::completed,         Termination::node_limit,
                                     Termination::time_budget,       Termination::value_reached,
                                     Termination::cancelled,         Termination::stopped,
                                     Termination::game_over_at_start};
  bool known = false;
  for (Termination t : kAll)
    if (termination == termination_name(t)) {
      stats.termination = t;
      known = true;
    }
  if (field.has("message")) {
    stats.message = field.at("message").string();
    if (!known)
      field.at("termination")
          .fail(
              "must be one of completed, node_limit, time_budget, "
              "value_reached, cancelled, stopped, "
              "game_over_at_start");
  } else {
    // sentinel/1 wrote the words alone ("node limit reached (300 >= 300)").
    stats.message = termination;
    stats.termination = termination.rfind("node limit", 0) == 0    ? Termination::node_limit
                        : termination.rfind("time budget", 0) == 0 ? Termination::time_budget
                        : termination.rfind("cancelled", 0) == 0   ? Termination::cancelled
                        : termination.rfind("the game is over", 0) == 0
                            ? Termination::game_over_at_start
                            : Termination::completed;
  }
  stats.timed = field.has("seconds");
  if (stats.timed) {
    stats.seconds = field.at("seconds").number();
    if (stats.seconds < 0) field.at("seconds").fail("must not be negative");
  }
  const char* count = field.has("iterations") ? "iterations" : field.has("nodes") ? "nodes" : "";
  if (*count) stats.iterations = static_cast<std::size_t>(field.at(count).integer(0, 1LL << 62));
  return stats;
}

std::vector<PursuerLeg> read_legs(const JsonField& field, long long limit) {
  std::vector<PursuerLeg> legs;
  for (std::size_t k = 0; k < field.size(); ++k) {
    const JsonField leg = field.at(k);
    if (!leg.json().is_object() || !leg.has("waypoints") || !leg.has("chase"))
      leg.fail(
          "must be {\"waypoints\": [[x, y], ...], \"chase\": i or null} and maybe "
          "\"t\": [seconds, ...] or \"headings\": [rad, ...]");
    PursuerLeg out;
    out.waypoints = leg.at("waypoints").points();
    if (!leg.at("chase").is_null()) out.chase = static_cast<int>(leg.at("chase").integer(0, limit));
    if (leg.has("t")) out.times = leg.at("t").numbers();
    if (leg.has("headings")) out.headings = leg.at("headings").numbers();
    legs.push_back(std::move(out));
  }
  return legs;
}

/// The document's "scenario" member. parse_scenario names a bad field as a scenario file has it
/// ("arena.width"); inside a result it is the member "scenario.arena.width" (after the
/// document's source, if any), so that the message names a path the document has.
Scenario scenario_member(const JsonField& field) {
  try {
    return parse_scenario(field.json().dump(), field.path());
  } catch (const InputError& e) {
    if (e.field() == field.path()) throw;  // the member itself ("must be a mapping")
    // (An unknown key at the scenario's top level is named "scenario (top level)" in a file.)
    const std::string name =
        e.field() == "scenario (top level)" ? field.path() : field.path() + "." + e.field();
    if (e.value().empty() && std::string(e.what()) == e.field() + ": " + e.rule())
      throw InputError::plain(name, e.rule());
    throw InputError(name, e.value(), e.rule());
  }
}

/// The state the game ended in, as far as the document says: every evader where its last
/// sample is, captured or escaped at its event.
GameState final_state_of(const Flight& flight, std::size_t evaders) {
  GameState state;
  if (!flight.trajectory.t.empty()) {
    state.time = flight.trajectory.t.back();
    state.pursuer = flight.trajectory.pursuer.back();
  }
  for (std::size_t i = 0; i < evaders; ++i) {
    EvaderState e;
    // (A trajectory read holds a sample at least; the origin only keeps the state defined.)
    e.position = flight.trajectory.t.empty() ? Vec2::Zero() : flight.trajectory.evaders[i].back();
    state.evaders.push_back(e);
  }
  for (const CaptureEvent& c : flight.captures) {
    EvaderState& e = state.evaders[static_cast<std::size_t>(c.evader)];
    e = {c.point, EvaderStatus::captured, c.time, c.knife_edge};
  }
  for (const EscapeEvent& x : flight.escape_events) {
    EvaderState& e = state.evaders[static_cast<std::size_t>(x.evader)];
    e = {x.point, EvaderStatus::escaped, x.time, false};
  }
  return state;
}

}  // namespace

Flight read_flight(const JsonField& root, std::size_t n) {
  Flight flight;
  const long long limit = static_cast<long long>(n) - 1;
  if (root.has("order")) flight.order = read_order(root.at("order"), limit);
  if (root.has("exact") && !root.at("exact").is_null()) flight.exact = root.at("exact").boolean();
  flight.value = root.at("value").outcome(n);
  const JsonField captures = root.at("captures");
  for (std::size_t i = 0; i < captures.size(); ++i) {
    const JsonField c = captures.at(i);
    flight.captures.push_back({static_cast<int>(c.at("evader").integer(0, limit)),
                               c.at("time").number(), c.at("point").point(),
                               c.at("distance").number(),
                               c.has("knife_edge") && c.at("knife_edge").boolean()});
    if (c.has("chasing") && !c.at("chasing").is_null())
      flight.captures.back().chasing = static_cast<int>(c.at("chasing").integer(0, limit));
  }
  const JsonField escapes = root.at("escape_events");
  for (std::size_t i = 0; i < escapes.size(); ++i) {
    const JsonField e = escapes.at(i);
    const std::string reason = e.has("reason") ? e.at("reason").string() : "safe_house";
    if (reason != "safe_house" && reason != "time_limit")
      e.at("reason").fail("must be \"safe_house\" or \"time_limit\"");
    flight.escape_events.push_back(
        {static_cast<int>(e.at("evader").integer(0, limit)),
         e.has("time") ? e.at("time").number() : 0.0,
         e.has("point") ? e.at("point").point() : Vec2::Zero(),
         reason == "safe_house" ? EscapeReason::safe_house : EscapeReason::time_limit});
  }
  flight.trajectory = read_trajectory(root.at("trajectory"), n);
  flight.final_state = final_state_of(flight, n);
  return flight;
}

void check_json_format(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("format"))
    throw InputError::plain(
        source, std::string("is not a Sentinel JSON: it has no \"format\": \"") + kJsonFormat +
                    "\" member (docs/json.md)");
  if (j["format"] != kJsonFormat && j["format"] != kJsonFormatPrevious)
    throw InputError(source + ": format", j["format"].dump(),
                     std::string("this build reads \"") + kJsonFormat + "\" and \"" +
                         kJsonFormatPrevious + "\" only");
}

ResultDocument read_result(const JsonField& root, const ResultNeeds& needs) {
  // A document's root is named by its source ("SOURCE:") or not at all; a result nested in
  // another (a plan's snapshots[2]) by its own path, which has no ':' to drop.
  const std::string& path = root.path();
  check_json_format(root.json(), path.empty()         ? "result"
                                 : path.back() == ':' ? path.substr(0, path.size() - 1)
                                                      : path);
  ResultDocument doc;
  if (root.has("kind")) doc.kind = root.at("kind").string();
  if (needs.scenario || root.has("scenario")) {
    const JsonField scenario = root.at("scenario");
    doc.scenario = scenario_member(scenario);
  }
  if (root.has("warnings"))
    for (std::size_t i = 0; i < root.at("warnings").size(); ++i)
      doc.warnings.push_back(root.at("warnings").at(i).string());
  const long long limit = evader_limit(doc);
  // (Left empty when the document names none: a sentinel/1 value or simulation.)
  doc.result.method = root.has("method") ? root.at("method").string() : "";
  if (root.has("legs")) {
    doc.result.legs = read_legs(root.at("legs"), limit);
    doc.path_member = "legs";
    doc.has_path = true;
    if (root.has("waypoints")) (void)root.at("waypoints").points();
  } else if (root.has("waypoints")) {
    doc.result.legs = {PursuerLeg(root.at("waypoints").points())};
    doc.path_member = "waypoints";
    doc.has_path = true;
  } else if (needs.path) {
    root.at("legs");  // throws: missing
  }
  const bool game = root.has("value") || root.has("captures") || root.has("trajectory") ||
                    root.has("escape_events");
  if (needs.flight || game) {
    if (!doc.scenario) root.at("scenario");  // throws: the game needs its evaders
    doc.result.flight = read_flight(root, doc.scenario->evader_count());
    doc.has_flight = true;
  } else {
    if (root.has("order")) doc.result.flight.order = read_order(root.at("order"), limit);
    if (root.has("exact") && !root.at("exact").is_null())
      doc.result.flight.exact = root.at("exact").boolean();
  }
  if (root.has("stats")) {
    doc.stats = read_stats(root.at("stats"));
    doc.result.stats = *doc.stats;
  }
  return doc;
}

ResultDocument read_path_document(const nlohmann::json& document, const std::string& source) {
  const JsonField root = JsonField::root(document, source, "the path to fly");
  if (document.is_object()) {
    ResultDocument doc = read_result(root, {});
    if (!doc.has_path)
      throw InputError::plain(source, "has no \"waypoints\" (a plan or simulation result has)");
    return doc;
  }
  if (!document.is_array())
    throw InputError(source, document.dump().substr(0, 60),
                     "must be a JSON list of points [x, y] (or poses [x, y, heading]), or a "
                     "Sentinel result");
  ResultDocument doc;
  doc.result.method = "file";
  std::vector<Vec2> points;
  std::vector<double> headings;
  // Points [x, y], or a vehicle's poses [x, y, heading] (docs/model.md §7): one kind throughout.
  const std::size_t arity =
      !document.empty() && document[0].is_array() && document[0].size() == 3 ? 3 : 2;
  for (std::size_t i = 0; i < document.size(); ++i) {
    const JsonField w = root.at(i);
    bool numbers = w.json().is_array() && w.size() == arity;
    for (std::size_t c = 0; numbers && c < arity; ++c) numbers = w.json()[c].is_number();
    if (!numbers)
      throw InputError("waypoints[" + std::to_string(i) + "]", w.json().dump(),
                       arity == 2 ? "must be a point [x, y] of two numbers"
                                  : "must be a pose [x, y, heading] of three numbers, as "
                                    "waypoints[0] is");
    points.push_back({w.json()[0].get<double>(), w.json()[1].get<double>()});
    if (arity == 3) headings.push_back(w.at(2).number());
  }
  if (arity == 2)
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = root.at(i).point();
  doc.result.legs = {PursuerLeg(std::move(points))};
  doc.result.legs.front().headings = std::move(headings);
  doc.path_member = "waypoints";
  doc.has_path = true;
  return doc;
}

std::vector<PursuerLeg> legs_in_arena(const ResultDocument& document, const Arena& arena,
                                      const std::string& prefix) {
  std::vector<PursuerLeg> legs = document.result.legs;
  for (std::size_t k = 0; k < legs.size(); ++k)
    for (std::size_t i = 0; i < legs[k].waypoints.size(); ++i) {
      Vec2& x = legs[k].waypoints[i];
      const std::string field =
          prefix + (document.path_member == "legs"
                        ? "legs[" + std::to_string(k) + "].waypoints[" + std::to_string(i) + "]"
                        : "waypoints[" + std::to_string(i) + "]");
      // Points a hair outside (rounding in a written plan) are within the capture tolerance.
      if (!arena.contains(x, 1e-9 * arena.scale()))
        throw InputError(field, format_point(x), "must be a finite point inside the arena");
      x = clamp_to_arena(arena, x);
    }
  return legs;
}

Result path_result(const Scenario& scenario, const ResultDocument& document,
                   const std::string& prefix) {
  Result result;
  result.method = "file";
  result.legs = legs_in_arena(document, scenario.arena, prefix);
  const std::vector<int>& order = document.result.flight.order;
  if (!order.empty()) validate_order(order, scenario.evader_count(), prefix + "order");
  result.flight = fly(scenario, PursuerPath(result.legs, order));
  result.stats.timed = false;
  return result;
}

}  // namespace sentinel
