// A Sentinel result JSON read into typed values for drawing, every field checked on the way
// so that drawing never meets a surprise: a missing or malformed field is an InputError that
// names it (e.g. "snapshots[2].tree.nodes[7].position") before any file is touched.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sentinel/geometry.hpp"

namespace sentinel::plot {

/// A JSON value together with its path in the document, for messages.
class Field {
 public:
  /// `purpose` says what needs the value ("the tree figure"); it ends every "missing" message.
  Field(const nlohmann::json& value, std::string path, std::string purpose);

  const nlohmann::json& json() const { return *value_; }
  const std::string& path() const { return path_; }

  bool has(const std::string& key) const;
  /// The member `key`; InputError when this is not an object or the member is missing.
  Field at(const std::string& key) const;
  /// The element `index`; InputError when this is not an array or is too short.
  Field at(std::size_t index) const;
  /// Element count of an array; InputError when this is not one.
  std::size_t size() const;
  /// A finite number.
  double number() const;
  /// A finite number or null (nullopt).
  std::optional<double> number_or_null() const;
  /// An integer in [low, high].
  long integer(long low, long high) const;
  /// [x, y] of two finite numbers.
  Vec2 point() const;
  std::string string() const;
  /// Throws InputError(path, compact value, rule).
  [[noreturn]] void fail(const std::string& rule) const;

 private:
  const nlohmann::json* value_;
  std::string path_;
  std::string purpose_;
};

struct ScenarioView {
  double width = 0, height = 0;
  Vec2 safe_center{0, 0};
  double safe_radius = 0;
  Vec2 pursuer_start{0, 0};
  double pursuer_speed = 0, capture_radius = 0, evader_speed = 0;
  std::vector<Vec2> evader_starts;

  std::size_t evader_count() const { return evader_starts.size(); }
  double speed_ratio() const { return pursuer_speed / evader_speed; }
};

struct CaptureView {
  int evader = 0;
  double time = 0;
  Vec2 point{0, 0};  ///< the evader's position when caught
  double distance = 0;
};

struct TrajectoryView {
  std::vector<double> t;
  std::vector<Vec2> pursuer;
  std::vector<std::vector<Vec2>> evaders;  ///< one path per evader, as long as t
};

struct ValueView {
  int escapes = 0;
  std::optional<double> distance;  ///< closest capture distance; none when nobody is caught
};

struct TreeNodeView {
  int id = 0;
  Vec2 position{0, 0};
  int parent = -1;        ///< -1 for the root
  int first_parent = -1;  ///< the parent when the node was inserted
  long added = 0;         ///< tree size when inserted (the root: 0)
  std::string kind;       ///< "root", "sample" or "spawn"
  std::uint64_t captured_mask = 0;
  std::vector<int> captured;
};

struct TreeView {
  int best = -1;
  std::vector<TreeNodeView> nodes;
  std::map<int, std::size_t> index_of_id;

  /// The node with id `id`, or nullptr.
  const TreeNodeView* node(int id) const;
};

/// One plan: the whole result, or one of its snapshots.
struct PlanView {
  TrajectoryView trajectory;
  std::vector<CaptureView> captures;
  std::vector<int> escapes;
  std::vector<Vec2> waypoints;
  std::optional<ValueView> value;
  std::optional<TreeView> tree;
  std::optional<long> node_count;  ///< stats.nodes, when present
};

/// One player's entries of a closed-loop run's "series" (sampled at RunSeriesView::t).
struct PlayerSeriesView {
  std::vector<Vec2> estimate;          ///< the Kalman filter's position estimate
  std::vector<double> speed_estimate;  ///< the Kalman filter's speed estimate (m/s)
  std::vector<bool> stationary_turn;   ///< the pursuer only: turning on the spot
};

/// A closed-loop run's "series": what the robots' controllers saw at each control instant.
struct RunSeriesView {
  std::vector<double> t;
  PlayerSeriesView pursuer;
  std::vector<PlayerSeriesView> evaders;  ///< one per evader

  /// The time intervals [from, to] during which the pursuer turned on the spot: each run of
  /// flagged samples, up to the next sample (the turn lasts until the control instant after).
  std::vector<std::pair<double, double>> stationary_turns() const;
};

struct ProgressPoint {
  long nodes = 0;
  double seconds = 0;
  int escapes = 0;
  std::optional<double> distance;
};

ScenarioView read_scenario(const Field& result);
/// The plan held by `holder` (the result or a snapshot); the tree is read when `need_tree`.
PlanView read_plan(const Field& holder, const ScenarioView& scenario, bool need_tree);
/// A closed-loop run's "series" when the result has one (nullopt otherwise), every list as long
/// as series.t and one entry per evader; InputError naming the field otherwise.
std::optional<RunSeriesView> read_series(const Field& result, std::size_t evader_count);
/// A closed-loop run's "planned" (the plan's own model replay) when the result has one.
std::optional<PlanView> read_planned(const Field& result, const ScenarioView& scenario);
/// "progress": at least one point.
std::vector<ProgressPoint> read_progress(const Field& result);
/// "snapshots": at least one, each with its tree.
std::vector<PlanView> read_snapshots(const Field& result, const ScenarioView& scenario);

/// The time at which evader `evader` stopped moving for good (its escape time when it
/// escaped): the first sample after which its position never changes again.
double time_stopped(const TrajectoryView& trajectory, std::size_t evader);

}  // namespace sentinel::plot
