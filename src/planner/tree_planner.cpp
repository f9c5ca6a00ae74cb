// The tree planner of docs/planner.md (thesis algorithms 4–8).
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>

#include "sentinel/evader_model.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/simulation.hpp"

namespace sentinel {

class Workers {
 public:
  explicit Workers(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

namespace {

using Clock = std::chrono::steady_clock;

/// Uniform in [0, 1) from the generator's bits, the same on every platform (the standard
/// distributions are implementation-defined).
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// A state reached through a knife-edge capture (EvaderState::knife_edge): the continuous game
/// may not have that capture, so no plan may rest on it. So is a state whose last leg ended
/// within a hair of a capture: whether the capture falls just before the leg's end (on the
/// open-loop leg, a knife-edge) or just after depends on the last digits of the integration.
bool has_knife_edge(const GameConstants& game, const GameState& state) {
  const double tie = game.capture_radius + 2.0 * robust_capture_depth(game);
  return std::any_of(state.evaders.begin(), state.evaders.end(), [&](const EvaderState& e) {
    return (e.status == EvaderStatus::captured && e.knife_edge) ||
           (e.status == EvaderStatus::free && (e.position - state.pursuer).norm() <= tie);
  });
}

/// Worse than the outcome of any game: the value and bound of such a state.
Outcome unusable(const GameState& state) {
  return {static_cast<int>(state.evaders.size()) + 1, -std::numeric_limits<double>::infinity()};
}

}  // namespace

TreePlanner::TreePlanner(const Scenario& scenario, const PlannerSettings& settings,
                         std::unique_ptr<NearestNeighbors> neighbors)
    : scenario_(scenario), game_(scenario_), settings_(settings), neighbors_(std::move(neighbors)) {
  settings_.validate();
  game_.integration_tolerance = settings_.integration_tolerance * game_.arena.scale();
  game_.robust_depth *= 2.0;
  value_options_.robust_only = true;
  // The settings' node limit is a hard cap; a solve() that stops earlier (a snapshot, a
  // caller's own condition) may end an iteration with the sample's spawned node, so that
  // stopping and resuming grows the same tree as one run.
  node_cap_ = settings_.max_nodes;
  workers_ = std::make_unique<Workers>(settings_.threads > 0 ? static_cast<int>(settings_.threads)
                                                             : tbb::task_arena::automatic);
}

TreePlanner::~TreePlanner() = default;

void TreePlanner::clear() {
  nodes_.clear();
  capture_set_count_.clear();
  neighbors_->clear();
  best_ = -1;
  stats_ = {};
  solved_seconds_ = 0.0;
  rewires_.clear();
  root_policy_.reset();
}

bool TreePlanner::spawning() const {
  // With r = 0 a capture on an open-loop leg is a coincidence that the continuous game does
  // not guarantee (docs/planner.md): captures are left to the one-by-one policy, whose
  // feedback makes them certain, and no capture-set subtrees are grown.
  return game_.capture_radius > 0.0;
}

bool TreePlanner::cannot_beat(const Outcome& bound, const Outcome& needed) const {
  return settings_.bound_pruning && !bound.better_than(needed);
}

Outcome TreePlanner::raised(const Outcome& outcome) const {
  return {outcome.escapes, outcome.distance + settings_.bound_slack};
}

Outcome TreePlanner::upper_bound(const GameState& state) const {
  if (has_knife_edge(game_, state)) return unusable(state);
  // Against Isaacs' evader, the one-on-one value of each free evader bounds the distance at
  // which it can ever be captured, whatever the pursuer does; an evader that can escape now
  // always will (docs/model.md §3). Captured evaders keep their distance. Neither can improve as
  // the game goes on, so the bound of a node holds for its whole subtree.
  Outcome bound = outcome_of(game_, state);
  for (std::size_t i = 0; i < state.evaders.size(); ++i) {
    const EvaderState& ev = state.evaders[i];
    if (ev.status != EvaderStatus::free) continue;
    const EvaderIntent intent = evader_intent(game_.one_on_one(i), state.pursuer, ev.position);
    if (intent.escaping)
      ++bound.escapes;
    else
      bound.distance = std::min(bound.distance, game_.capture_distance(intent.target));
  }
  bound.distance += settings_.bound_slack;
  return bound;
}

std::optional<ValueResult> TreePlanner::evaluate(const GameState& state) const {
  if (has_knife_edge(game_, state)) return ValueResult{unusable(state), {}, 0, true};
  return state_value(game_, state, value_options_);
}

std::optional<ValueResult> TreePlanner::evaluate_above(const GameState& state,
                                                       const Outcome& threshold) const {
  if (has_knife_edge(game_, state)) return std::nullopt;
  return state_value_above(game_, state, threshold, value_options_);
}

template <class Task>
void TreePlanner::run_parallel(std::size_t count, Task&& task) {
  if (count < 2 || settings_.threads == 1) {
    for (std::size_t i = 0; i < count; ++i) task(i);
    return;
  }
  workers_->arena.execute(
      [&] { tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) { task(i); }); });
}

ValueResult TreePlanner::value_of(const GameState& state) {
  ++stats_.value_evaluations;
  if (has_knife_edge(game_, state)) return {unusable(state), {}, 0};
  return state_value(game_, state, value_options_);
}

std::optional<ValueResult> TreePlanner::value_above(const GameState& state,
                                                    const Outcome& threshold) {
  ++stats_.value_evaluations;
  if (has_knife_edge(game_, state)) return std::nullopt;
  return state_value_above(game_, state, threshold, value_options_);
}

Vec2 TreePlanner::edge_target(const GameState& from, const Node& node) const {
  // (A vehicle's spawn chases by feedback: it flies to no waypoint.)
  if (node.kind == PlanTree::EdgeKind::spawn && !vehicle())
    if (const auto waypoint = chase_waypoint(game_, from, node.chase_evader)) return *waypoint;
  return node.target;
}

GameState TreePlanner::steer(const GameState& parent_state, const Node& node) const {
  // Every edge is a straight flight to a waypoint (a chase flies the one-on-one pursuit's
  // line to chase_waypoint): what a replay of the plan's waypoints does. A vehicle's edge is
  // the shortest Dubins path to the sampled pose, and its spawn the vehicle's own chase until
  // the capture (docs/planner.md "A vehicle"): what a replay of its legs does.
  GameState state = parent_state;
  if (node.kind == PlanTree::EdgeKind::root) return state;
  RunOptions options;
  options.fast_forward = true;
  const auto fly = [&](PursuerDriver&& driver) { Simulator(game_).run(state, driver, options); };
  if (vehicle() && node.kind == PlanTree::EdgeKind::spawn)
    fly(PolicyDriver({node.chase_evader}));
  else if (vehicle())
    fly(PosePathDriver({{node.target, node.target_heading}}));
  else
    fly(WaypointDriver({edge_target(parent_state, node)}));
  return state;
}

double TreePlanner::travel_time(const GameState& from, const Vec2& q, double heading) const {
  if (!vehicle()) return (from.pursuer - q).norm() / game_.pursuer_speed;
  return shortest_dubins_path({from.pursuer, from.pursuer_heading}, {q, heading}, game_.turn_radius)
             .length() /
         game_.pursuer_speed;
}

bool TreePlanner::catchable(const GameState& from, int evader) const {
  if (!vehicle()) return chase_waypoint(game_, from, evader).has_value();
  // A vehicle's spawn chases by feedback (docs/model.md §7): any free evader that cannot
  // escape now, and only with r > 0 (spawning()).
  const EvaderState& e = from.evaders[evader];
  return e.status == EvaderStatus::free &&
         !evader_intent(game_.one_on_one(static_cast<std::size_t>(evader)), from.pursuer,
                        e.position)
              .escaping;
}

bool TreePlanner::make_spawn(int parent, int evader, Node& out) {
  const GameState& from = nodes_[parent].state;
  if (!catchable(from, evader)) return false;
  out = Node{};
  out.parent = out.first_parent = parent;
  out.kind = PlanTree::EdgeKind::spawn;
  out.chase_evader = evader;
  if (!vehicle()) out.target = *chase_waypoint(game_, from, evader);
  out.state = steer(from, out);
  out.bound = upper_bound(out.state);
  out.value = value_of(out.state);
  return true;
}

void TreePlanner::setup() {
  clear();
  rng_.seed(settings_.seed);
  Node root;
  root.state = GameState::initial(scenario_, game_);
  root.kind = PlanTree::EdgeKind::root;
  root.value = value_of(root.state);
  root.bound = upper_bound(root.state);
  const int id = add_node(std::move(root));
  // Thesis algorithm 6: one subtree per first capture from the start.
  if (spawning() && nodes_[id].state.free_count() >= 3) {
    for (std::size_t i = 0; i < nodes_[id].state.evaders.size() && room_for_node(); ++i) {
      if (past_deadline()) {
        stats_.cut_short = true;
        break;
      }
      Node spawn;
      if (make_spawn(id, static_cast<int>(i), spawn)) add_node(std::move(spawn));
    }
  }
}

std::size_t TreePlanner::warm_start(const std::vector<Vec2>& waypoints) {
  require_point_pursuer(scenario_, "a warm start from waypoints");
  if (nodes_.empty()) setup();
  std::size_t added = 0;
  int parent = 0;
  for (const Vec2& w : waypoints) {
    if (!room_for_node() || nodes_[parent].state.over()) break;
    // The sample's own rules: inside the arena (a plan's waypoints are), and not a repeat of
    // where the pursuer already is (an edge that goes nowhere adds nothing).
    if ((w - nodes_[parent].state.pursuer).norm() <= game_.epsilon) continue;
    Node node;
    node.kind = PlanTree::EdgeKind::sample;
    node.target = w;
    node.parent = node.first_parent = parent;
    node.state = steer(nodes_[parent].state, node);
    node.bound = upper_bound(node.state);
    node.value = value_of(node.state);
    parent = add_node(std::move(node));
    ++added;
  }
  return added;
}

int TreePlanner::add_node(Node node) {
  const int id = static_cast<int>(nodes_.size());
  node.added = nodes_.size();
  node.captured = node.state.captured_set();
  node.escaped = node.state.escaped_set();
  neighbors_->set(id, node.state.pursuer);
  ++capture_set_count_[node.captured];
  if (node.parent >= 0) nodes_[node.parent].children.push_back(id);
  nodes_.push_back(std::move(node));
  note_value(id);
  return id;
}

void TreePlanner::update_masks(int id) {
  Node& node = nodes_[id];
  EvaderSet captured = node.state.captured_set();
  if (!(captured == node.captured)) {
    --capture_set_count_[node.captured];
    ++capture_set_count_[captured];
    node.captured = std::move(captured);
  }
  node.escaped = node.state.escaped_set();
}

void TreePlanner::note_value(int node) {
  const Node& n = nodes_[node];
  if (!n.fresh || !n.value_known) return;
  // Ties keep the older node, so the result does not depend on evaluation order.
  if (best_ < 0 || n.value.outcome.better_than(nodes_[best_].value.outcome) ||
      (n.value.outcome == nodes_[best_].value.outcome && node < best_))
    best_ = node;
}

void TreePlanner::recompute_best() {
  best_ = -1;
  for (std::size_t i = 0; i < nodes_.size(); ++i) note_value(static_cast<int>(i));
}

void TreePlanner::ensure_value(int node) {
  Node& n = nodes_[node];
  if (n.value_known) return;
  n.value = value_of(n.state);
  n.value_known = true;
  note_value(node);
}

void TreePlanner::refresh(int node) {
  if (nodes_[node].fresh) return;
  // The stale chain up to the first fresh ancestor, re-steered top-down along each node's own
  // edge (thesis appendix B, update_descendants, done when the node is needed).
  std::vector<int> chain;
  for (int n = node; !nodes_[n].fresh; n = nodes_[n].parent) chain.push_back(n);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    Node& c = nodes_[*it];
    const GameState& from = nodes_[c.parent].state;
    c.target = edge_target(from, c);
    const Vec2 previous_position = c.state.pursuer;
    c.state = steer(from, c);
    c.bound = upper_bound(c.state);
    c.fresh = true;
    c.value_known = false;
    update_masks(*it);
    if (c.state.pursuer != previous_position) neighbors_->set(*it, c.state.pursuer);
    // Its value matters now only if it could be the best node.
    if (c.bound.better_than(nodes_[best_].value.outcome)) ensure_value(*it);
  }
}

void TreePlanner::refresh_all() {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    refresh(static_cast<int>(i));
    ensure_value(static_cast<int>(i));
  }
}

double TreePlanner::spacing() const {
  if (settings_.min_spacing > 0.0) return settings_.min_spacing;
  const double area = game_.arena.width * game_.arena.height;
  const double n = static_cast<double>(std::max<std::size_t>(nodes_.size(), 1));
  return std::min(0.05 * game_.arena.scale(), 0.5 * std::sqrt(area / n));
}

double TreePlanner::near_radius() const {
  const double gamma = settings_.gamma > 0.0
                           ? settings_.gamma
                           : std::sqrt(2.0 * game_.arena.width * game_.arena.height);
  const double n = static_cast<double>(nodes_.size());
  if (n <= 1.0) return 0.0;
  // A vehicle samples (x, y, θ): the law of three dimensions (docs/planner.md "A vehicle").
  return gamma * std::pow(std::log(n) / n, vehicle() ? 1.0 / 3.0 : 0.5);
}

double TreePlanner::sample_heading() {
  if (!vehicle()) return 0.0;
  return (2.0 * uniform01(rng_) - 1.0) * std::numbers::pi;
}

Vec2 TreePlanner::sample_position() {
  // Thesis §4.3.1: redraw until the sample keeps the minimum spacing from every node. After
  // 64 refusals the spacing is halved for this sample, so a crowded tree never stalls.
  double required = spacing();
  for (int tries = 0;; ++tries) {
    if (tries == 64) {
      tries = 0;
      required *= 0.5;
    }
    const Vec2 q{uniform01(rng_) * game_.arena.width, uniform01(rng_) * game_.arena.height};
    double distance = 0.0;
    if (neighbors_->nearest(q, distance) < 0 || distance >= required) return q;
  }
}

void TreePlanner::connect_sample(const Vec2& q, double heading) {
  // Candidate parents: the nearest node and every node within the near radius (docs/planner.md).
  double nearest_distance = 0.0;
  const int nearest = neighbors_->nearest(q, nearest_distance);
  neighbors_->within(q, near_radius(), scratch_);
  if (nearest >= 0 && !std::binary_search(scratch_.begin(), scratch_.end(), nearest))
    scratch_.insert(std::lower_bound(scratch_.begin(), scratch_.end(), nearest), nearest);
  std::vector<int> candidates;
  for (int c : scratch_) {
    refresh(c);
    if (!nodes_[c].state.over()) candidates.push_back(c);  // a finished game gains nothing
  }
  if (candidates.empty()) candidates.push_back(0);
  // Candidates in order of arrival at q (the parent that gets there first is the best one
  // about three times in four), each skipped unsteered when its bound cannot beat the best V
  // found so far; at most `connect_candidates` are steered.
  // Each arrival computed once (a vehicle's is a Dubins path, 20 % of a plan's time when the
  // sort recomputed it per comparison), then sorted stably: the same order as before.
  std::vector<std::pair<double, int>> by_arrival;
  by_arrival.reserve(candidates.size());
  for (int c : candidates)
    by_arrival.emplace_back(nodes_[c].state.time + travel_time(nodes_[c].state, q, heading), c);
  std::stable_sort(by_arrival.begin(), by_arrival.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t k = 0; k < by_arrival.size(); ++k) candidates[k] = by_arrival[k].second;
  Node node;
  node.kind = PlanTree::EdgeKind::sample;
  node.target = q;
  node.target_heading = heading;
  int chosen = -1;
  // In fixed batches of two (fixed, so that the result does not depend on the number of
  // threads): every candidate of a batch is steered and valued against the best V of the
  // batches before it, on both cores; the batch is then merged in arrival order. This chooses
  // exactly what one candidate at a time would.
  constexpr std::size_t kBatch = 2;
  struct Trial {
    int parent = -1;
    GameState state;
    Outcome bound;
    bool cut_by_bound = false;
    std::optional<ValueResult> value;
  };
  std::size_t next = 0, steered = 0;
  const std::size_t limit = settings_.connect_candidates;
  while (next < candidates.size()) {
    if (chosen >= 0 && past_deadline()) {
      stats_.cut_short = true;
      break;
    }
    std::array<Trial, kBatch> batch;
    std::size_t size = 0;
    while (next < candidates.size() && size < kBatch && (limit == 0 || steered + size < limit)) {
      const int c = candidates[next++];
      if (chosen >= 0 && cannot_beat(nodes_[c].bound, raised(node.value.outcome))) {
        ++stats_.bound_skips;
        continue;
      }
      batch[size++].parent = c;
    }
    if (size == 0) break;
    steered += size;
    // A candidate must beat the best so far by more than bound_slack (less is integration
    // noise): so candidates whose bound only ties it, common where V is flat, are skipped.
    const Outcome threshold = raised(node.value.outcome);
    const bool have_best = chosen >= 0;
    const auto trial = [&](std::size_t i) {
      Trial& t = batch[i];
      t.state = steer(nodes_[t.parent].state, node);
      t.bound = upper_bound(t.state);
      if (have_best && cannot_beat(t.bound, threshold)) {
        t.cut_by_bound = true;
        return;
      }
      // Only a candidate that beats the best so far matters; V then stops early on the others.
      t.value = have_best ? evaluate_above(t.state, threshold) : evaluate(t.state);
    };
    run_parallel(size, trial);
    for (std::size_t i = 0; i < size; ++i) {
      Trial& t = batch[i];
      if (t.cut_by_bound) {
        ++stats_.bound_skips;
        continue;
      }
      ++stats_.value_evaluations;
      if (t.value && (chosen < 0 || t.value->outcome.better_than(raised(node.value.outcome)))) {
        chosen = t.parent;
        node.state = std::move(t.state);
        node.bound = t.bound;
        node.value = std::move(*t.value);
      }
    }
  }
  node.parent = node.first_parent = chosen;
  const int id = add_node(std::move(node));

  int spawned = -1;
  if (spawning() && nodes_[id].state.free_count() >= 3 && room_for_node()) {
    const std::size_t before = nodes_.size();
    spawn_from(id);
    if (nodes_.size() > before) spawned = static_cast<int>(before);
  }
  rewire_near(id);
  if (spawned >= 0) rewire_near(spawned);
}

void TreePlanner::spawn_from(int parent) {
  // SpawnNode with ChooseType (thesis §4.4.1, eq. 4.4): capture one catchable evader, chosen
  // with probability proportional to the size of its capture set's subtree plus ε.
  const GameState& from = nodes_[parent].state;
  std::vector<int> choices;
  std::vector<double> weights;
  double total = 0.0;
  for (std::size_t i = 0; i < from.evaders.size(); ++i) {
    if (!catchable(from, static_cast<int>(i))) continue;
    const auto found = capture_set_count_.find(nodes_[parent].captured.with(i));
    const double weight =
        (found == capture_set_count_.end() ? 0.0 : static_cast<double>(found->second)) +
        settings_.choose_type_epsilon;
    choices.push_back(static_cast<int>(i));
    weights.push_back(weight);
    total += weight;
  }
  if (choices.empty()) return;
  double pick = uniform01(rng_) * total;
  std::size_t j = 0;
  while (j + 1 < choices.size() && pick >= weights[j]) pick -= weights[j++];
  Node spawn;
  if (make_spawn(parent, choices[j], spawn)) add_node(std::move(spawn));
}

bool TreePlanner::past_deadline() const {
  return value_options_.deadline && Clock::now() >= *value_options_.deadline;
}

bool TreePlanner::is_ancestor(int ancestor, int node) const {
  for (int a = nodes_[node].parent; a >= 0; a = nodes_[a].parent)
    if (a == ancestor) return true;
  return false;
}

Outcome TreePlanner::subtree_best(int node) const {
  // Stale nodes count with their last known value: the rule asks whether the best plan found
  // below the node improves.
  Outcome best = nodes_[node].value.outcome;
  std::vector<int> stack(nodes_[node].children.begin(), nodes_[node].children.end());
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (nodes_[n].value.outcome.better_than(best)) best = nodes_[n].value.outcome;
    stack.insert(stack.end(), nodes_[n].children.begin(), nodes_[n].children.end());
  }
  return best;
}

void TreePlanner::rewire_near(int candidate_parent) {
  // Thesis algorithm 8: nearby nodes of the same capture set that are not ancestors of the
  // candidate parent may be re-steered from it.
  if (nodes_[candidate_parent].state.over()) return;
  std::vector<int> near;
  neighbors_->within(nodes_[candidate_parent].state.pursuer, near_radius(), near);
  for (int m : near) {
    if (past_deadline()) {
      stats_.cut_short = true;
      return;
    }
    const Node& n = nodes_[m];
    const Node& p = nodes_[candidate_parent];
    if (m == candidate_parent || n.parent < 0 || n.parent == candidate_parent) continue;
    if (!(n.captured == p.captured) || !(n.escaped == p.escaped)) continue;
    if (is_ancestor(m, candidate_parent)) continue;
    if (try_rewire(candidate_parent, m)) ++stats_.rewires;
  }
}

void TreePlanner::mark_subtree_stale(int node, const std::vector<int>& keep) {
  std::vector<int> stack(nodes_[node].children.begin(), nodes_[node].children.end());
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (std::find(keep.begin(), keep.end(), n) == keep.end()) {
      nodes_[n].fresh = false;
      nodes_[n].value_known = false;
    }
    stack.insert(stack.end(), nodes_[n].children.begin(), nodes_[n].children.end());
  }
}

bool TreePlanner::try_rewire(int new_parent, int m) {
  // Nothing below the new parent can beat its bound: most candidates end here, untouched.
  if (cannot_beat(nodes_[new_parent].bound, raised(nodes_[m].value.outcome))) {
    ++stats_.bound_skips;
    return false;
  }
  // Arriving at the node's position later than it does now almost never improves it
  // (measured: 0.5% of such attempts, against 22% for earlier arrivals).
  const double arrival =
      nodes_[new_parent].state.time + travel_time(nodes_[new_parent].state, nodes_[m].state.pursuer,
                                                  nodes_[m].state.pursuer_heading);
  if (arrival > nodes_[m].state.time + settings_.rewire_lateness) return false;
  refresh(m);
  ensure_value(m);
  const Node& n = nodes_[m];
  if (!(n.captured == nodes_[new_parent].captured) || !(n.escaped == nodes_[new_parent].escaped))
    return false;
  const Outcome reference =
      settings_.rewire_rule == RewireRule::node ? n.value.outcome : subtree_best(m);
  // An improvement must exceed bound_slack (less is integration noise), so that a bound that
  // only ties the reference, as everywhere V is flat, skips the candidate unsteered.
  const Outcome needed = raised(reference);
  if (cannot_beat(nodes_[new_parent].bound, needed)) {
    ++stats_.bound_skips;
    return false;
  }
  // The rewired node is reached by a straight move to where it is now (thesis: Steer(x_check,
  // x_P,near)), whatever its edge was.
  Node edge;
  edge.kind = PlanTree::EdgeKind::sample;
  edge.target = n.state.pursuer;
  edge.target_heading = n.state.pursuer_heading;
  GameState moved = steer(nodes_[new_parent].state, edge);
  if (!(moved.captured_set() == n.captured) || !(moved.escaped_set() == n.escaped))
    return false;  // the new edge would change the capture set: another subtree's business
  const Outcome moved_bound = upper_bound(moved);
  if (cannot_beat(moved_bound, needed)) {
    ++stats_.bound_skips;
    return false;
  }
  std::optional<ValueResult> value = value_above(moved, needed);
  int improved = value ? m : -1;
  ValueResult improved_value = value ? *value : ValueResult{};
  // The subtree rule: re-steer the descendants tentatively, skipping every branch whose bound
  // cannot beat the reference; the first improvement decides.
  std::unordered_map<int, GameState> tentative;
  if (improved < 0 && settings_.rewire_rule == RewireRule::subtree) {
    std::vector<int> stack(n.children.begin(), n.children.end());
    while (!stack.empty() && improved < 0) {
      const int top = stack.back();
      stack.pop_back();
      const Node& child = nodes_[top];
      const GameState& from = child.parent == m ? moved : tentative.at(child.parent);
      GameState state = steer(from, child);
      if (cannot_beat(upper_bound(state), needed)) {
        ++stats_.bound_skips;
        continue;
      }
      if (auto v = value_above(state, needed)) {
        improved = top;
        improved_value = std::move(*v);
      }
      tentative.emplace(top, std::move(state));
      stack.insert(stack.end(), child.children.begin(), child.children.end());
    }
  }
  if (improved < 0) return false;

  rewires_.push_back({m, n.parent, new_parent, n.captured, n.escaped, nodes_[new_parent].captured,
                      nodes_[new_parent].escaped, reference, improved_value.outcome, improved});
  set_parent(m, new_parent);
  {
    Node& r = nodes_[m];
    r.kind = PlanTree::EdgeKind::sample;
    r.target = edge.target;
    r.target_heading = edge.target_heading;
    r.chase_evader = -1;
    r.state = std::move(moved);
    r.bound = moved_bound;
    r.fresh = true;
    r.value_known = improved == m;
    if (improved == m) r.value = improved_value;
    update_masks(m);
  }
  // The path down to the improved node keeps its tentative states; the rest of the subtree
  // is re-steered only when next used.
  std::vector<int> path;
  for (int k = improved; k != m; k = nodes_[k].parent) path.push_back(k);
  mark_subtree_stale(m, path);
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    Node& c = nodes_[*it];
    c.target = edge_target(nodes_[c.parent].state, c);
    const Vec2 previous_position = c.state.pursuer;
    c.state = std::move(tentative.at(*it));
    c.bound = upper_bound(c.state);
    c.fresh = true;
    c.value_known = *it == improved;
    if (*it == improved) c.value = improved_value;
    update_masks(*it);
    if (c.state.pursuer != previous_position) neighbors_->set(*it, c.state.pursuer);
  }
  if (!nodes_[best_].fresh) {
    // Only the node rule can leave the best node behind a worse path: find the new best.
    refresh(best_);
    ensure_value(best_);
    recompute_best();
  }
  note_value(improved);
  return true;
}

void TreePlanner::set_parent(int node, int parent) {
  auto& siblings = nodes_[nodes_[node].parent].children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), node));
  nodes_[node].parent = parent;
  nodes_[parent].children.push_back(node);
}

std::vector<int> TreePlanner::path_to(int node) const {
  std::vector<int> path;
  for (int n = node; n >= 0; n = nodes_[n].parent) path.push_back(n);
  std::reverse(path.begin(), path.end());
  return path;
}

PlannerSummary TreePlanner::solve(const StopCondition& stop, const ProgressCallback& progress) {
  const Clock::time_point clock_start = Clock::now();
  const double offset = solved_seconds_;
  // V's searches stop at the run's deadline: the earlier of its time budget (seconds of
  // planning, counted over every solve) and any absolute deadline it shares with a caller.
  std::optional<Clock::time_point> deadline = stop.deadline_limit();
  if (const std::optional<double> limit = stop.time_limit()) {
    const Clock::time_point own =
        clock_start + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(std::max(*limit - offset, 0.0)));
    deadline = deadline ? std::min(*deadline, own) : own;
  }
  value_options_.deadline = deadline;
  if (nodes_.empty()) setup();
  auto elapsed = [&] { return offset + seconds_since(clock_start); };
  // No iteration starts within a grace period of the deadline (5% of this call's time, at
  // most 10 ms): the one under way then normally ends before the deadline can cut it short,
  // and a timed run stays reproducible by its node count (PlannerSummary::cut_short).
  const double grace =
      deadline
          ? std::max(std::min(0.05 * std::chrono::duration<double>(*deadline - clock_start).count(),
                              0.01),
                     0.0)
          : 0.0;
  const auto effort = [&] {
    Effort e;
    e.iterations = nodes_.size();
    e.seconds = elapsed() + grace;
    e.now = Clock::now() +
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(grace));
    // (A best that is the placeholder of no game, while every node is a knife-edge, is none.)
    if (nodes_[best_].value.outcome.escapes <= static_cast<int>(nodes_[best_].state.evaders.size()))
      e.best = nodes_[best_].value.outcome;
    return e;
  };
  double last_report = 0.0;
  auto report = [&](bool improved) {
    if (!progress) return;
    // Why: while every node is a knife-edge (a pursuer starting within the tie distance of a
    // free evader), the best value is the placeholder `unusable` ({n + 1 escapes, −∞}), the
    // outcome of no game: there is nothing to report yet (docs/numerics.md).
    if (nodes_[best_].value.outcome.escapes > static_cast<int>(nodes_[best_].state.evaders.size()))
      return;
    last_report = seconds_since(clock_start);
    progress({nodes_.size(), offset + last_report, nodes_[best_].value.outcome, improved});
  };
  report(true);
  PlannerSummary& summary = stats_;
  stop_ = &stop;
  if (nodes_[0].state.over()) {
    summary.termination = Termination::game_over_at_start;
    summary.message = "the game is over at the start: nothing to plan";
  } else {
    Effort now = effort();
    while (room_for_node() && !stop.reached(now)) {
      const Outcome before = nodes_[best_].value.outcome;
      const Vec2 q = sample_position();
      connect_sample(q, sample_heading());
      if (nodes_[best_].value.outcome.better_than(before))
        report(true);
      else if (progress && seconds_since(clock_start) - last_report >= 0.1)
        report(false);
      now = effort();
    }
    if (stop.reached(now)) {
      summary.message = stop.describe(now);
      summary.termination = stop.termination(now);
    } else {
      // The settings' node limit, a hard cap whatever the caller's condition.
      summary.message = "node limit reached (" + std::to_string(nodes_.size()) +
                        " >= " + std::to_string(node_cap_) + ")";
      summary.termination = Termination::node_limit;
    }
  }
  stop_ = nullptr;
  summary.nodes = nodes_.size();
  summary.seconds = solved_seconds_ = elapsed();
  summary.best = nodes_[best_].value.outcome;
  value_options_.deadline.reset();
  return summary;
}

const char* edge_kind_name(PlanTree::EdgeKind kind) {
  return kind == PlanTree::EdgeKind::root     ? "root"
         : kind == PlanTree::EdgeKind::sample ? "sample"
                                              : "spawn";
}

PlanTree TreePlanner::tree() const {
  // As the nodes stand: a node left stale by a rewire shows its last known state and value
  // (it is re-steered only when next used).
  PlanTree tree;
  tree.best = best_;
  tree.nodes.reserve(nodes_.size());
  for (const Node& n : nodes_)
    tree.nodes.push_back(
        {n.state.pursuer, vehicle() ? std::optional(n.state.pursuer_heading) : std::nullopt,
         n.parent, n.first_parent, n.added, n.kind, n.captured, n.escaped, n.value.outcome});
  return tree;
}

}  // namespace sentinel
