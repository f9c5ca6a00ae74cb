#include "result_view.hpp"

#include <cmath>
#include <limits>

#include "sentinel/error.hpp"

namespace sentinel::plot {
namespace {

/// How to get a field that Sentinel only writes on request, so that the message says more
/// than "missing".
std::string hint_for(const std::string& key) {
  if (key == "tree") return " (write it with `sentinel plan --json --tree`)";
  if (key == "snapshots") return " (write them with `sentinel plan --json --snapshots N1,N2,...`)";
  if (key == "progress") return " (written by `sentinel plan --json`)";
  if (key == "trajectory" || key == "scenario")
    return " (written by `sentinel value|simulate|plan --json`)";
  return "";
}

/// A short rendering of a JSON value for messages (whole arrays can be huge).
std::string compact(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

constexpr int kMaxEvaders = 64;  // capture sets are 64-bit masks

}  // namespace

Field::Field(const nlohmann::json& value, std::string path, std::string purpose)
    : value_(&value), path_(std::move(path)), purpose_(std::move(purpose)) {}

bool Field::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

Field Field::at(const std::string& key) const {
  const std::string child = path_.empty() ? key : path_ + "." + key;
  if (!value_->is_object()) fail("must be a JSON object");
  const auto it = value_->find(key);
  if (it == value_->end())
    throw InputError(child, "missing", "needed by " + purpose_ + hint_for(key));
  return Field(*it, child, purpose_);
}

Field Field::at(std::size_t index) const {
  if (!value_->is_array()) fail("must be a JSON list");
  const std::string child = path_ + "[" + std::to_string(index) + "]";
  if (index >= value_->size()) throw InputError(child, "missing", "needed by " + purpose_);
  return Field((*value_)[index], child, purpose_);
}

std::size_t Field::size() const {
  if (!value_->is_array()) fail("must be a JSON list");
  return value_->size();
}

double Field::number() const {
  if (!value_->is_number()) fail("must be a number");
  const double x = value_->get<double>();
  if (!std::isfinite(x)) fail("must be finite");
  return x;
}

std::optional<double> Field::number_or_null() const {
  if (value_->is_null()) return std::nullopt;
  if (!value_->is_number()) fail("must be a number or null");
  return number();
}

long Field::integer(long low, long high) const {
  if (!value_->is_number_integer()) fail("must be an integer");
  const long x = value_->get<long>();
  if (x < low || x > high)
    fail("must be an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
  return x;
}

Vec2 Field::point() const {
  if (!value_->is_array() || value_->size() != 2 || !(*value_)[0].is_number() ||
      !(*value_)[1].is_number())
    fail("must be a point [x, y] of two numbers");
  const Vec2 x{(*value_)[0].get<double>(), (*value_)[1].get<double>()};
  if (!std::isfinite(x.x()) || !std::isfinite(x.y())) fail("must be a finite point");
  return x;
}

std::string Field::string() const {
  if (!value_->is_string()) fail("must be a string");
  return value_->get<std::string>();
}

void Field::fail(const std::string& rule) const {
  throw InputError(path_, compact(*value_), rule);
}

const TreeNodeView* TreeView::node(int id) const {
  const auto it = index_of_id.find(id);
  return it == index_of_id.end() ? nullptr : &nodes[it->second];
}

ScenarioView read_scenario(const Field& result) {
  const Field scenario = result.at("scenario");
  ScenarioView view;
  const Field arena = scenario.at("arena");
  view.width = arena.at("width").number();
  view.height = arena.at("height").number();
  if (view.width <= 0) arena.at("width").fail("must be positive");
  if (view.height <= 0) arena.at("height").fail("must be positive");
  const Field safe = scenario.at("safe_house");
  view.safe_center = safe.at("center").point();
  view.safe_radius = safe.at("radius").number();
  if (view.safe_radius <= 0) safe.at("radius").fail("must be positive");
  const Field pursuer = scenario.at("pursuer");
  view.pursuer_start = pursuer.at("position").point();
  view.pursuer_speed = pursuer.at("speed").number();
  view.capture_radius = pursuer.has("capture_radius") ? pursuer.at("capture_radius").number() : 0;
  const Field evaders = scenario.at("evaders");
  view.evader_speed = evaders.at("speed").number();
  if (view.pursuer_speed <= 0) pursuer.at("speed").fail("must be positive");
  if (view.evader_speed <= 0) evaders.at("speed").fail("must be positive");
  const Field positions = evaders.at("positions");
  if (positions.size() == 0) positions.fail("must list at least one evader");
  if (positions.size() > kMaxEvaders)
    positions.fail("at most " + std::to_string(kMaxEvaders) + " evaders can be drawn");
  for (std::size_t i = 0; i < positions.size(); ++i)
    view.evader_starts.push_back(positions.at(i).point());
  return view;
}

namespace {

/// A list of sample times: at least one, never going back.
std::vector<double> read_times(const Field& t) {
  std::vector<double> times;
  if (t.size() == 0) t.fail("must hold at least one sample");
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double time = t.at(i).number();
    if (i > 0 && time < times.back()) t.at(i).fail("must not be earlier than the sample before");
    times.push_back(time);
  }
  return times;
}

TrajectoryView read_trajectory(const Field& field, std::size_t evader_count) {
  TrajectoryView view;
  const Field t = field.at("t");
  view.t = read_times(t);
  const std::size_t samples = view.t.size();
  const Field pursuer = field.at("pursuer");
  if (pursuer.size() != samples)
    pursuer.fail("must have as many samples as " + t.path() + " (" + std::to_string(samples) + ")");
  for (std::size_t i = 0; i < samples; ++i) view.pursuer.push_back(pursuer.at(i).point());
  const Field evaders = field.at("evaders");
  if (evaders.size() != evader_count)
    evaders.fail("must hold one path per evader of scenario.evaders.positions (" +
                 std::to_string(evader_count) + ")");
  for (std::size_t e = 0; e < evader_count; ++e) {
    const Field path = evaders.at(e);
    if (path.size() != samples)
      path.fail("must have as many samples as " + t.path() + " (" + std::to_string(samples) + ")");
    std::vector<Vec2> points;
    points.reserve(samples);
    for (std::size_t i = 0; i < samples; ++i) points.push_back(path.at(i).point());
    view.evaders.push_back(std::move(points));
  }
  return view;
}

int read_evader_index(const Field& field, std::size_t evader_count) {
  return static_cast<int>(field.integer(0, static_cast<long>(evader_count) - 1));
}

ValueView read_value(const Field& field) {
  ValueView value;
  value.escapes = static_cast<int>(field.at("escapes").integer(0, kMaxEvaders));
  value.distance = field.at("distance").number_or_null();
  return value;
}

TreeView read_tree(const Field& field, std::size_t evader_count) {
  TreeView tree;
  const Field nodes = field.at("nodes");
  if (nodes.size() == 0) nodes.fail("must hold at least the root");
  constexpr long kMaxId = std::numeric_limits<int>::max();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Field node = nodes.at(i);
    TreeNodeView view;
    view.id = static_cast<int>(node.at("id").integer(0, kMaxId));
    view.position = node.at("position").point();
    view.parent = static_cast<int>(node.at("parent").integer(-1, kMaxId));
    // Older trees (and hand-made ones) may lack the insertion history; the current parent and
    // the list order stand in for it.
    view.first_parent = node.has("first_parent")
                            ? static_cast<int>(node.at("first_parent").integer(-1, kMaxId))
                            : view.parent;
    view.added = node.has("added") ? node.at("added").integer(0, std::numeric_limits<long>::max())
                                   : static_cast<long>(i);
    view.kind = node.has("kind") ? node.at("kind").string() : (view.parent < 0 ? "root" : "sample");
    if (node.has("captured")) {
      const Field captured = node.at("captured");
      for (std::size_t c = 0; c < captured.size(); ++c) {
        const int evader = read_evader_index(captured.at(c), evader_count);
        view.captured.push_back(evader);
        view.captured_mask |= std::uint64_t{1} << evader;
      }
    }
    if (!tree.index_of_id.emplace(view.id, tree.nodes.size()).second)
      node.at("id").fail("must be unique within the tree");
    tree.nodes.push_back(std::move(view));
  }
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const TreeNodeView& node = tree.nodes[i];
    if (node.parent >= 0 && !tree.node(node.parent))
      nodes.at(i).at("parent").fail("must be the id of a node of the tree, or -1 for the root");
    if (node.first_parent >= 0 && !tree.node(node.first_parent))
      nodes.at(i).at("first_parent").fail("must be the id of a node of the tree, or -1");
  }
  if (field.has("best")) {
    tree.best = static_cast<int>(field.at("best").integer(-1, kMaxId));
    if (tree.best >= 0 && !tree.node(tree.best))
      field.at("best").fail("must be the id of a node of the tree");
  }
  return tree;
}

}  // namespace

PlanView read_plan(const Field& holder, const ScenarioView& scenario, bool need_tree) {
  PlanView plan;
  const std::size_t evaders = scenario.evader_count();
  plan.trajectory = read_trajectory(holder.at("trajectory"), evaders);
  const Field captures = holder.at("captures");
  for (std::size_t i = 0; i < captures.size(); ++i) {
    const Field capture = captures.at(i);
    plan.captures.push_back({read_evader_index(capture.at("evader"), evaders),
                             capture.at("time").number(), capture.at("point").point(),
                             capture.at("distance").number()});
  }
  const Field escapes = holder.at("escape_events");
  for (std::size_t i = 0; i < escapes.size(); ++i)
    plan.escapes.push_back(read_evader_index(escapes.at(i).at("evader"), evaders));
  if (holder.has("waypoints")) {
    const Field waypoints = holder.at("waypoints");
    for (std::size_t i = 0; i < waypoints.size(); ++i)
      plan.waypoints.push_back(waypoints.at(i).point());
  }
  if (holder.has("value")) plan.value = read_value(holder.at("value"));
  if (need_tree) plan.tree = read_tree(holder.at("tree"), evaders);
  if (holder.has("stats") && holder.at("stats").has("nodes"))
    plan.node_count = holder.at("stats").at("nodes").integer(0, std::numeric_limits<long>::max());
  return plan;
}

namespace {

/// A list as long as `samples` (a run's series.t): every series entry is sampled with it.
Field series_list(const Field& holder, const std::string& key, std::size_t samples) {
  const Field list = holder.at(key);
  if (list.size() != samples)
    list.fail("must have as many samples as series.t (" + std::to_string(samples) + ")");
  return list;
}

PlayerSeriesView read_player_series(const Field& field, std::size_t samples, bool pursuer) {
  PlayerSeriesView view;
  const Field estimate = series_list(field, "estimate", samples);
  const Field speed = series_list(field, "speed_estimate", samples);
  for (std::size_t i = 0; i < samples; ++i) {
    view.estimate.push_back(estimate.at(i).point());
    view.speed_estimate.push_back(speed.at(i).number());
  }
  // Only the pursuer's controller turns on the spot (eq. 6.9 of the thesis, docs/closed-loop.md).
  if (pursuer) {
    const Field turns = series_list(field, "stationary_turn", samples);
    for (std::size_t i = 0; i < samples; ++i) {
      if (!turns.at(i).json().is_boolean()) turns.at(i).fail("must be true or false");
      view.stationary_turn.push_back(turns.at(i).json().get<bool>());
    }
  }
  // Not drawn, but part of the format: checked so that a truncated series is caught whole.
  for (const char* key : {"heading", "speed"})
    if (field.has(key)) {
      const Field list = series_list(field, key, samples);
      for (std::size_t i = 0; i < samples; ++i) list.at(i).number();
    }
  return view;
}

}  // namespace

std::vector<std::pair<double, double>> RunSeriesView::stationary_turns() const {
  std::vector<std::pair<double, double>> spans;
  const std::vector<bool>& turning = pursuer.stationary_turn;
  for (std::size_t i = 0; i < turning.size(); ++i) {
    if (!turning[i]) continue;
    std::size_t end = i;
    while (end + 1 < turning.size() && turning[end + 1]) ++end;
    spans.emplace_back(t[i], t[std::min(end + 1, t.size() - 1)]);
    i = end;
  }
  return spans;
}

std::optional<RunSeriesView> read_series(const Field& result, std::size_t evader_count) {
  if (!result.has("series")) return std::nullopt;
  const Field series = result.at("series");
  RunSeriesView view;
  view.t = read_times(series.at("t"));
  const std::size_t samples = view.t.size();
  view.pursuer = read_player_series(series.at("pursuer"), samples, true);
  const Field evaders = series.at("evaders");
  if (evaders.size() != evader_count)
    evaders.fail("must hold one entry per evader (" + std::to_string(evader_count) + ")");
  for (std::size_t e = 0; e < evader_count; ++e)
    view.evaders.push_back(read_player_series(evaders.at(e), samples, false));
  return view;
}

std::optional<PlanView> read_planned(const Field& result, const ScenarioView& scenario) {
  if (!result.has("planned")) return std::nullopt;
  return read_plan(result.at("planned"), scenario, false);
}

std::vector<ProgressPoint> read_progress(const Field& result) {
  const Field progress = result.at("progress");
  if (progress.size() == 0) progress.fail("must hold at least one point");
  std::vector<ProgressPoint> points;
  for (std::size_t i = 0; i < progress.size(); ++i) {
    const Field entry = progress.at(i);
    ProgressPoint point;
    point.nodes = entry.at("nodes").integer(0, std::numeric_limits<long>::max());
    point.seconds = entry.at("seconds").number();
    if (point.seconds < 0) entry.at("seconds").fail("must not be negative");
    point.escapes = static_cast<int>(entry.at("escapes").integer(0, kMaxEvaders));
    point.distance = entry.at("distance").number_or_null();
    points.push_back(point);
  }
  return points;
}

std::vector<PlanView> read_snapshots(const Field& result, const ScenarioView& scenario) {
  const Field snapshots = result.at("snapshots");
  if (snapshots.size() == 0)
    snapshots.fail("must hold at least one snapshot (`sentinel plan --snapshots N1,N2,...`)");
  std::vector<PlanView> plans;
  for (std::size_t i = 0; i < snapshots.size(); ++i) {
    plans.push_back(read_plan(snapshots.at(i), scenario, true));
    if (!plans.back().node_count)
      snapshots.at(i).at("stats").at("nodes");  // throws: the panel title needs it
  }
  return plans;
}

double time_stopped(const TrajectoryView& trajectory, std::size_t evader) {
  const std::vector<Vec2>& path = trajectory.evaders[evader];
  std::size_t last_move = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (path[i] != path[i - 1]) last_move = i;
  return trajectory.t[last_move];
}

}  // namespace sentinel::plot
