// The tree planner (docs/planner.md; thesis algorithms 4–8): an anytime RRT*-style tree whose nodes
// are game states and whose edges are straight pursuer moves or one-on-one captures.
//
//   G. Lau, "Path Planning Algorithms for Autonomous Border Patrol Vehicles", M.A.Sc. thesis,
//   University of Toronto, 2012, chapter 4 (SP2E: algorithms 4–5; SP3E: algorithms 6–8).
//   S. Karaman, E. Frazzoli, "Sampling-based algorithms for optimal motion planning",
//   IJRR 30(7), 2011 (RRT*).
//
// One implementation serves any number of evaders: with two it is the thesis' SP2E; with
// three its SP3E (subtrees per capture set, SpawnNode, ChooseType); with more, every state
// with three or more free evaders spawns, as docs/planner.md extends it.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "sentinel/flight.hpp"
#include "sentinel/nearest_neighbors.hpp"
#include "sentinel/result_reader.hpp"
#include "sentinel/value.hpp"

namespace sentinel {

class Workers;  // the planner's threads (TBB, private to the planner)

/// How a nearby node is judged when rewiring it to a new parent is considered.
enum class RewireRule {
  /// Rewire when the best V anywhere in the node's subtree improves, its descendants
  /// re-steered with it (thesis §4.4.2, algorithm 8). The tree's best value never decreases.
  subtree,
  /// Rewire when the node's own V improves (thesis §4.3.4, algorithm 5, and appendix B);
  /// descendants are re-steered but may get worse.
  node,
};

/// Every setting of the planner, defaulted and documented here; `validate()` names the field,
/// its value and the rule of a bad one. A value of 0 for `min_spacing` or `gamma` selects the
/// automatic default described at the field.
struct PlannerSettings {
  /// Stop once the tree holds this many nodes (0: no node limit; then time_budget must be set).
  std::size_t max_nodes = 1000;
  /// Stop after this many seconds of planning (0: no time limit). With max_nodes too, the
  /// first limit reached stops the run.
  double time_budget = 0.0;
  /// Seeds the one random generator every random choice is drawn from.
  std::uint64_t seed = 1;
  /// Minimum distance between a new sample and every node, metres (thesis §4.3.1: 0.25 m).
  /// 0 = automatic: min(0.05·max(W, H), 0.5·sqrt(W·H / n)) for a tree of n nodes, so that
  /// the spacing shrinks as the tree grows (a fixed 0.25 m jams a 5 m arena near 250 nodes).
  double min_spacing = 0.0;
  /// γ of the near radius γ·sqrt(log n / n), metres. 0 = automatic: sqrt(2·W·H), the
  /// thesis' 5·sqrt(log(n/2)/(n/2)) for its 5 m arena and RRT*'s bound γ > 2·sqrt(1.5·W·H/π).
  double gamma = 0.0;
  /// ε of ChooseType (thesis eq. 4.4): evader i is spawned with probability proportional to
  /// (nodes in that capture set's subtree + ε); larger ε, less bias to big subtrees.
  double choose_type_epsilon = 1.0;
  RewireRule rewire_rule = RewireRule::subtree;
  /// Connect steers at most this many candidate parents, in order of their arrival at the
  /// sample (0: all of them, as the thesis does). At equal planning time 8 gave better plans
  /// than all of them on the thesis-arena suite (docs/benchmarks.md); at equal node counts
  /// slightly worse ones.
  std::size_t connect_candidates = 8;
  /// Rewire tries a near node only when the new parent reaches its position at most this
  /// many seconds later than its current parent does (+∞: always, as the thesis does; later
  /// arrivals improved a node in 0.5% of attempts, earlier ones in 22%).
  double rewire_lateness = 0.0;
  /// Upper bound of a state's value, used to skip V for candidate parents and rewires that
  /// cannot win: the one-on-one (SPSE) value of every free evader bounds its capture
  /// distance whatever the pursuer does. `bound_slack` metres absorb integration error.
  double bound_slack = 1e-6;
  /// Skip, unsteered, every candidate parent and rewire whose bound cannot beat what it must
  /// (the bound above). false steers and values every one, as the thesis' Connect does: with
  /// connect_candidates = 0 the tree is the same, only slower, because the bound is admissible
  /// (the tests check that equality; docs/planner.md).
  bool bound_pruning = true;
  /// Local error per integration step of the planner's own simulations, as a fraction of the
  /// arena's larger side. Looser than the 1e-9 of reported games (docs/planner.md): the plan
  /// is always replayed at the reporting accuracy, and this only has to keep the tree's
  /// ranking and knife-edge test sound (the tree's knife-edge depth is 2e-5 of the side,
  /// twice the reported one, so a capture it counts on is robust in the replay too).
  double integration_tolerance = 1e-7;
  /// Threads the planner may use (0: every core). Work is split in fixed batches, so the
  /// result is the same for any number.
  std::size_t threads = 0;

  /// Throws InputError for a setting out of range.
  void validate() const;
  /// The run's limits, each maybe left out: a time budget alone means "plan for that long",
  /// with no node limit; neither keeps the defaults.
  void set_limits(std::optional<std::size_t> nodes, std::optional<double> budget);
  /// The settings' limits as a stop condition: max_nodes || time_budget.
  StopCondition limits() const;
  /// The limits a plan of `scenario` takes when its caller sets none (docs/planner.md, "The
  /// default limits"): 1000 nodes; beyond kExactOrderEvaders evaders, where every node pays an
  /// anytime order search, kManyEvadersNodes nodes or kManyEvadersSeconds, whichever comes
  /// first, so that a plan of a dozen evaders ends in seconds, not minutes.
  void set_default_limits(const Scenario& scenario);
  static constexpr std::size_t kExactOrderEvaders = 7;
  static constexpr std::size_t kManyEvadersNodes = 300;
  static constexpr double kManyEvadersSeconds = 20.0;
};

/// Best value so far, reported as the tree grows.
struct PlannerProgress {
  std::size_t nodes = 0;
  double seconds = 0.0;
  Outcome best;
  /// False for the periodic heartbeat (every 0.1 s, for progress bars) that repeats the best.
  bool improved = true;
};
using ProgressCallback = std::function<void(const PlannerProgress&)>;

/// How a run ended (Ceres' Solver::Summary idea).
struct PlannerSummary {
  Termination termination = Termination::node_limit;
  std::string message;
  std::size_t nodes = 0;
  double seconds = 0.0;
  Outcome best;
  std::size_t value_evaluations = 0;  ///< V computed (the dominant cost)
  std::size_t bound_skips = 0;        ///< V skipped thanks to the upper bound
  std::size_t rewires = 0;
  /// Whether the time budget's deadline cut an iteration short (a Connect with fewer
  /// candidates, a partial rewire). The planner stops starting iterations a grace period
  /// before the deadline, so that this is rare; when it is false, `--nodes nodes` with the
  /// same seed grows the very same tree (docs/planner.md "Stopping").
  bool cut_short = false;
  /// One line: termination, nodes, time, best value.
  std::string brief_report() const;
  /// The summary as every method's Stats (iterations: the tree's nodes).
  Stats stats() const { return {termination, message, seconds, nodes}; }
};

/// The tree as drawn and written (docs/json.md "Tree nodes"): every node's pursuer position,
/// its parents and how it was made, the evaders captured and escaped on the way, and its V.
/// A snapshot, taken on request (Plan::tree), that shares nothing with the planner.
struct PlanTree {
  /// How a node was reached: the root; a sampled position steered to (thesis §4.3.2, Steer);
  /// a capture spawned by ChooseType (thesis §4.4.1, SpawnNode).
  enum class EdgeKind : std::uint8_t { root, sample, spawn };
  struct Node {
    Vec2 position{0.0, 0.0};
    /// A vehicle's heading there (rad, (−π, π]), the pose its edge arrives in; none for a
    /// point pursuer (docs/model.md §7).
    std::optional<double> heading;
    int parent = -1;        ///< -1 for the root
    int first_parent = -1;  ///< the parent when inserted (for drawing the tree's growth)
    std::size_t added = 0;  ///< the tree's size when inserted
    EdgeKind kind = EdgeKind::root;
    EvaderSet captured, escaped;
    Outcome value;
  };
  std::vector<Node> nodes;
  int best = -1;  ///< the best node's index
};
/// "root", "sample" or "spawn", as the JSON spells it.
const char* edge_kind_name(PlanTree::EdgeKind kind);

/// The anytime tree planner (a Planner: setup, solve(stop), result, clear).
class TreePlanner final : public Planner {
 public:
  TreePlanner(const Scenario& scenario, const PlannerSettings& settings,
              std::unique_ptr<NearestNeighbors> neighbors = make_kd_tree_neighbors());
  ~TreePlanner() override;
  TreePlanner(const TreePlanner&) = delete;
  TreePlanner& operator=(const TreePlanner&) = delete;

  /// Builds the root (and, with three or more free evaders and r > 0, its spawned children).
  void setup() override;
  /// Grows the tree until `stop` holds (setting it up first if needed; a time limit then
  /// covers the setup too, and every evaluation of V inside it); reports every improvement of
  /// the best value. May be called again to grow further: node counts and seconds are
  /// cumulative. The settings' max_nodes is a hard cap whatever `stop` says.
  PlannerSummary solve(const StopCondition& stop, const ProgressCallback& progress);
  Stats solve(const StopCondition& stop) override { return solve(stop, {}).stats(); }
  /// Warm start (thesis §7.2, replanning): after setup(), adds the straight flight through
  /// `waypoints` from the root as a chain of tree nodes, so that the tree holds the previous
  /// plan's path from the current state and its best value is at least that path's (re-steered
  /// from here, then the one-by-one policy). Stops early at the node limit or when the game
  /// ends on the way; returns the number of nodes added. Sets the tree up first if needed.
  std::size_t warm_start(const std::vector<Vec2>& waypoints);
  /// The plan of the best node (docs/planner.md "Result"): the tree path's waypoints as one
  /// leg, then the best order, flown in the exact model; stats of the last solve.
  Result result() const override;
  /// Forgets the tree (setup() again before solving).
  void clear() override;
  std::string method() const override { return "tree"; }

  /// A snapshot of the tree as it stands: a node left stale by a rewire shows its last known
  /// position and value (the planner re-steers it only when it next uses it).
  PlanTree tree() const;
  /// The order the one-by-one policy takes from the root: V's order there.
  std::vector<int> root_policy_order() const;
  /// The one-by-one policy from the root, flown (computed once, then remembered).
  const Flight& root_policy_flight() const;
  std::size_t size() const { return nodes_.size(); }
  const PlannerSummary& summary() const { return stats_; }
  const PlannerSettings& settings() const { return settings_; }

 private:
  friend class TreePlannerInspector;  // white-box tests (src/planner/tree_planner_inspector.hpp)

  /// A tree node: a game state reached from the parent by one edge.
  struct Node {
    GameState state;
    int parent = -1;
    int first_parent = -1;  ///< parent when inserted (for drawing the tree's growth)
    std::vector<int> children;
    PlanTree::EdgeKind kind = PlanTree::EdgeKind::root;
    /// sample: the sampled pursuer position; spawn: the waypoint flown (chase_waypoint of the
    /// parent state, recomputed whenever the parent changes).
    Vec2 target{0.0, 0.0};
    /// A vehicle's (docs/model.md §7): the heading of the sampled pose. A vehicle's spawn flies
    /// its own one-on-one chase and has neither target nor heading.
    double target_heading = 0.0;
    int chase_evader = -1;  ///< spawn (SpawnNode): the evader captured on the edge
    ValueResult value;      ///< V of `state` (its last known one while `value_known` is false)
    /// Upper bound of V at this node and every node below it: each free evader's one-on-one
    /// value, which no pursuer motion can raise (docs/model.md §3).
    Outcome bound;
    /// False once an ancestor was rewired: state, bound and value are those of the old path
    /// until the node is next used, when it is re-steered (lazily, so that a rewire costs
    /// only what it touches).
    bool fresh = true;
    bool value_known = true;  ///< value computed for the current state
    std::size_t added = 0;    ///< tree size when inserted
    /// Capture set (captured evaders) and escaped evaders: nodes rewire only within equal keys.
    EvaderSet captured, escaped;
  };

  /// One accepted rewire: what it improved (kept for the white-box tests).
  struct Rewire {
    int node, old_parent, new_parent;
    EvaderSet node_captured, node_escaped, parent_captured, parent_escaped;
    Outcome before;     ///< the reference the rule compared against (node or subtree best)
    Outcome after;      ///< the improved value that justified it
    int improved_node;  ///< the node whose new value beat the reference
  };

  int add_node(Node node);
  void connect_sample(const Vec2& q, double heading);
  void spawn_from(int parent);
  bool make_spawn(int parent, int evader, Node& out);
  Vec2 edge_target(const GameState& from, const Node& node) const;
  /// Re-steers `node` from `parent_state` along the node's own edge (the planner's Steer and
  /// SpawnNode).
  GameState steer(const GameState& parent_state, const Node& node) const;
  void rewire_near(int candidate_parent);
  bool try_rewire(int new_parent, int node);
  void mark_subtree_stale(int node, const std::vector<int>& keep);
  void refresh(int node);
  /// Re-steers every node left stale by rewires and computes every unknown value, so that
  /// the nodes describe the tree exactly.
  void refresh_all();
  void ensure_value(int node);
  void set_parent(int node, int parent);
  void update_masks(int node);
  Vec2 sample_position();
  /// A vehicle's sampled heading, uniform in [−π, π); 0 (and no draw) for a point pursuer.
  double sample_heading();
  bool vehicle() const { return game_.turn_radius > 0.0; }
  /// The shortest time from `from` to the pose (q, heading): a straight line for the point
  /// pursuer, the shortest Dubins path for a vehicle.
  double travel_time(const GameState& from, const Vec2& q, double heading) const;
  /// Whether `evader` can be captured by a spawn edge from `from`.
  bool catchable(const GameState& from, int evader) const;
  bool spawning() const;
  /// Whether one more node fits under the node limit: a spawned node counts like any other,
  /// so a run never ends with more nodes than it was given.
  bool room_for_node() const { return node_cap_ == 0 || nodes_.size() < node_cap_; }
  Outcome upper_bound(const GameState& state) const;
  /// `outcome` with bound_slack more distance: what a Connect candidate or a rewire must beat
  /// to count as an improvement.
  Outcome raised(const Outcome& outcome) const;
  /// Whether a candidate whose value can be at most `bound` is skipped unsteered, as unable to
  /// beat `needed` (never, without bound_pruning).
  bool cannot_beat(const Outcome& bound, const Outcome& needed) const;
  ValueResult value_of(const GameState& state);
  std::optional<ValueResult> evaluate(const GameState& state) const;
  std::optional<ValueResult> evaluate_above(const GameState& state, const Outcome& threshold) const;
  template <class Task>
  void run_parallel(std::size_t count, Task&& task);
  std::optional<ValueResult> value_above(const GameState& state, const Outcome& threshold);
  void note_value(int node);
  void recompute_best();
  bool is_ancestor(int ancestor, int node) const;
  Outcome subtree_best(int node) const;
  bool past_deadline() const;
  /// The Connect and Rewire radius γ·sqrt(log n / n) for the tree's current size n.
  double near_radius() const;
  /// The minimum spacing a new sample keeps from every node, at the tree's current size.
  double spacing() const;
  /// Node indices from the root to `node`.
  std::vector<int> path_to(int node) const;

  Scenario scenario_;
  GameConstants game_;
  PlannerSettings settings_;
  std::unique_ptr<NearestNeighbors> neighbors_;
  std::mt19937_64 rng_;
  std::vector<Node> nodes_;
  std::unordered_map<EvaderSet, std::size_t, EvaderSet::Hash>
      capture_set_count_;  ///< per capture set
  int best_ = -1;
  PlannerSummary stats_;
  double solved_seconds_ = 0.0;  ///< time spent in earlier solve() calls
  std::size_t node_cap_ = 0;     ///< settings' max_nodes: never more nodes (0: no cap)
  std::vector<Rewire> rewires_;
  std::vector<int> scratch_;
  /// V's limits: while solve() runs under a time limit, its deadline.
  ValueOptions value_options_;
  /// The stop condition of the solve() under way (checked inside long iterations).
  const StopCondition* stop_ = nullptr;
  std::unique_ptr<Workers> workers_;  ///< the threads the planner may use
  mutable std::optional<Flight> root_policy_;
};

/// A planned game, ready to report: the tree path's waypoints, then the best order.
struct Plan {
  Result result;             ///< method "tree": one leg of waypoints, flown (value, captures...)
  PlannerSettings settings;  ///< what it was planned with (so that it can be reproduced)
  PlannerSummary summary;
  std::vector<PlannerProgress> progress;  ///< every improvement, and the end of the run
  /// The tree, when asked for (PlanOptions::keep_tree, or snapshots): for drawing and the JSON.
  std::shared_ptr<const PlanTree> tree;
  std::vector<Plan> snapshots;  ///< the plan as it was at each requested node count

  /// The pursuer positions of the path's nodes after the root (the plan's one leg).
  const std::vector<Vec2>& waypoints() const { return result.legs.front().waypoints; }
};

class FiniteCheck;
/// Throws NumericalError (asserts without NDEBUG) naming the first number of `plan` (its
/// flight, waypoints, summary, progress, tree and snapshots) that is NaN or infinite where it
/// must be finite (docs/numerics.md). plan and replan check their results with it.
void check_finite(const FiniteCheck& check, const Plan& plan);

/// What plan() is asked for besides the settings.
struct PlanOptions {
  /// Called with every improvement of the best value, and every 0.1 s as a heartbeat.
  ProgressCallback progress;
  /// Also take the plan as it stood at each of these node counts (ascending).
  std::vector<std::size_t> snapshot_nodes;
  /// Keep a snapshot of the tree (Plan::tree) for drawing or the JSON.
  bool keep_tree = false;
  /// Stops the growth early (a cancel flag, a deadline shared with a caller, a value reached):
  /// the plan of the tree grown so far is returned, with the termination that stopped it. The
  /// settings' own limits apply as well.
  StopCondition stop;
};

/// Plans `scenario` with `settings` (validated) from scratch: setup, solve, result. A time
/// budget bounds the whole call's wall time, replays included.
Plan plan(const Scenario& scenario, const PlannerSettings& settings,
          const PlanOptions& options = {});

/// Replanning from a mid-game state (thesis §7.2): `scenario` is the game from here on
/// (continuation()); the tree is warm-started with `previous` (the waypoints of the plan being
/// flown that are still ahead, TreePlanner::warm_start) and grows until the settings' limits
/// or `stop` hold (a cancel flag of a loop whose state went out of date).
Plan replan(const Scenario& scenario, const PlannerSettings& settings,
            const std::vector<Vec2>& previous, const StopCondition& stop = {});

/// A plan as JSON (docs/json.md "plan"): the members every result has plus "settings", "stats",
/// "progress", and with the tree (when the plan kept one) every node ("tree") and the
/// snapshots requested, with a warning for each requested snapshot the run stopped before (a
/// time budget, a cancel).
nlohmann::json plan_to_json(const Scenario& scenario, const Plan& plan,
                            const std::vector<std::size_t>& snapshot_nodes = {});

/// A plan's document read back (docs/json.md "plan"): the members every result has
/// (read_result), and those of a plan — the improvements as the tree grew, the tree, its size,
/// and the snapshots, each a plan of its own. The one reader of plans, beside their writer.
struct PlanRecord {
  ResultDocument document;
  std::vector<PlannerProgress> progress;  ///< empty when the document has none
  std::optional<PlanTree> tree;
  std::optional<std::size_t> nodes;  ///< stats.nodes
  /// A snapshot's stats.requested_nodes: the count it was asked at (nodes may be one more).
  std::optional<std::size_t> requested_nodes;
  std::vector<PlanRecord> snapshots;
};
/// What a reader of a plan needs (a member needed and missing is an InputError naming it).
struct PlanNeeds {
  ResultNeeds result;
  bool progress = false;
  bool tree = false;
  bool snapshots = false;  ///< at least one, each with its tree and stats.nodes
};
/// Reads a plan (or any result, whose plan members are then absent) at `root`; `evaders`
/// bounds the indices a tree may name (the document's scenario's count when it has one).
PlanRecord read_plan_record(const JsonField& root, const PlanNeeds& needs);

}  // namespace sentinel
