// The tree planner of SPEC §5 (thesis algorithms 4–8).
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "sentinel/evader_model.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/simulation.hpp"

namespace sentinel {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Uniform in [0, 1) from the generator's bits, the same on every platform (the standard
/// distributions are implementation-defined).
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace

TreePlanner::TreePlanner(const Scenario& scenario, const PlannerSettings& settings,
                         std::unique_ptr<NearestNeighbors> neighbors)
    : scenario_(scenario), game_(scenario_), settings_(settings), neighbors_(std::move(neighbors)) {
  settings_.validate();
}

void TreePlanner::clear() {
  nodes_.clear();
  capture_set_count_.clear();
  neighbors_->clear();
  best_ = -1;
  stats_ = {};
  solved_seconds_ = 0.0;
  rewires_.clear();
}

void TreePlanner::setup() {
  clear();
  rng_.seed(settings_.seed);
  Node root;
  root.state = GameState::initial(scenario_, game_);
  root.kind = EdgeKind::root;
  root.value = state_value(game_, root.state);
  ++stats_.value_evaluations;
  const int id = add_node(std::move(root));
  // Thesis algorithm 6: one subtree per first capture from the start.
  if (nodes_[id].state.free_count() >= 3) {
    std::vector<EvaderIntent> intents;
    Simulator(game_).intents(nodes_[id].state, intents);
    for (std::size_t i = 0; i < intents.size(); ++i) {
      if (nodes_[id].state.evaders[i].status != EvaderStatus::free || intents[i].escaping) continue;
      Node spawn;
      spawn.parent = spawn.first_parent = id;
      spawn.kind = EdgeKind::chase;
      spawn.chase_evader = static_cast<int>(i);
      spawn.state = steer(nodes_[id].state, spawn);
      spawn.value = state_value(game_, spawn.state);
      ++stats_.value_evaluations;
      add_node(std::move(spawn));
    }
  }
}

GameState TreePlanner::steer(const GameState& parent_state, const Node& node) const {
  GameState state = parent_state;
  if (node.kind == EdgeKind::move) {
    WaypointDriver driver({node.target});
    Simulator(game_).run(state, driver);
  } else if (node.kind == EdgeKind::chase) {
    chase(game_, state, node.chase_evader);
  }
  return state;
}

int TreePlanner::add_node(Node node) {
  const int id = static_cast<int>(nodes_.size());
  node.added = nodes_.size();
  node.captured = node.state.captured_mask();
  node.escaped = node.state.escaped_mask();
  neighbors_->set(id, node.state.pursuer);
  ++capture_set_count_[node.captured];
  if (node.parent >= 0) nodes_[node.parent].children.push_back(id);
  nodes_.push_back(std::move(node));
  note_value(id);
  return id;
}

void TreePlanner::note_value(int node) {
  // Ties keep the older node, so the result does not depend on evaluation order.
  if (best_ < 0 || nodes_[node].value.outcome.better_than(nodes_[best_].value.outcome) ||
      (nodes_[node].value.outcome == nodes_[best_].value.outcome && node < best_))
    best_ = node;
}

void TreePlanner::recompute_best() {
  best_ = -1;
  for (std::size_t i = 0; i < nodes_.size(); ++i) note_value(static_cast<int>(i));
}

Outcome TreePlanner::upper_bound(const GameState& state) const {
  // Against Isaacs' evader, the one-on-one value of each free evader bounds the distance at
  // which it can ever be captured, whatever the pursuer does; an evader that can escape now
  // always will (SPEC §3). Captured evaders keep their distance.
  Outcome bound = outcome_of(game_, state);
  for (const EvaderState& ev : state.evaders) {
    if (ev.status != EvaderStatus::free) continue;
    const EvaderIntent intent = evader_intent(game_, state.pursuer, ev.position);
    if (intent.escaping)
      ++bound.escapes;
    else
      bound.distance = std::min(bound.distance, game_.capture_distance(intent.target));
  }
  bound.distance += settings_.bound_slack;
  return bound;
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
  return n > 1.0 ? gamma * std::sqrt(std::log(n) / n) : 0.0;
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

void TreePlanner::connect_sample(const Vec2& q) {
  // Candidate parents: the nearest node and every node within the near radius (SPEC §5).
  double nearest_distance = 0.0;
  const int nearest = neighbors_->nearest(q, nearest_distance);
  neighbors_->within(q, near_radius(), scratch_);
  if (nearest >= 0 && !std::binary_search(scratch_.begin(), scratch_.end(), nearest))
    scratch_.insert(std::lower_bound(scratch_.begin(), scratch_.end(), nearest), nearest);
  struct Candidate {
    int parent;
    GameState state;
    Outcome bound;
  };
  std::vector<Candidate> candidates;
  Node probe;
  probe.kind = EdgeKind::move;
  probe.target = q;
  for (int c : scratch_) {
    if (nodes_[c].state.over()) continue;  // a finished game gains nothing from moving
    GameState state = steer(nodes_[c].state, probe);
    const Outcome bound = upper_bound(state);
    candidates.push_back({c, std::move(state), bound});
  }
  if (candidates.empty()) {
    GameState state = steer(nodes_[0].state, probe);
    candidates.push_back({0, state, upper_bound(state)});
  }
  // Evaluate V in order of decreasing bound; once a bound cannot beat the best V found, no
  // later candidate can either.
  std::stable_sort(
      candidates.begin(), candidates.end(),
      [](const Candidate& a, const Candidate& b) { return a.bound.better_than(b.bound); });
  int chosen = -1;
  ValueResult chosen_value;
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    if (chosen >= 0 && !candidates[j].bound.better_than(chosen_value.outcome)) {
      stats_.bound_skips += candidates.size() - j;
      break;
    }
    // Only a candidate that beats the best so far matters; V then stops early on the others.
    std::optional<ValueResult> v =
        chosen < 0 ? std::optional<ValueResult>(state_value(game_, candidates[j].state))
                   : state_value_above(game_, candidates[j].state, chosen_value.outcome);
    ++stats_.value_evaluations;
    if (v) {
      chosen = static_cast<int>(j);
      chosen_value = std::move(*v);
    }
  }
  Node node;
  node.parent = node.first_parent = candidates[chosen].parent;
  node.kind = EdgeKind::move;
  node.target = q;
  node.state = std::move(candidates[chosen].state);
  node.value = std::move(chosen_value);
  const int id = add_node(std::move(node));

  int spawned = -1;
  if (nodes_[id].state.free_count() >= 3) {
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
  std::vector<EvaderIntent> intents;
  Simulator(game_).intents(from, intents);
  std::vector<int> choices;
  std::vector<double> weights;
  double total = 0.0;
  for (std::size_t i = 0; i < intents.size(); ++i) {
    if (from.evaders[i].status != EvaderStatus::free || intents[i].escaping) continue;
    const auto found = capture_set_count_.find(nodes_[parent].captured | (std::uint64_t{1} << i));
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
  spawn.parent = spawn.first_parent = parent;
  spawn.kind = EdgeKind::chase;
  spawn.chase_evader = choices[j];
  spawn.state = steer(from, spawn);
  spawn.value = state_value(game_, spawn.state);
  ++stats_.value_evaluations;
  add_node(std::move(spawn));
}

bool TreePlanner::is_ancestor(int ancestor, int node) const {
  for (int a = nodes_[node].parent; a >= 0; a = nodes_[a].parent)
    if (a == ancestor) return true;
  return false;
}

Outcome TreePlanner::subtree_best(int node) const {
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
  std::vector<int> near;
  neighbors_->within(nodes_[candidate_parent].state.pursuer, near_radius(), near);
  const Node& p = nodes_[candidate_parent];
  if (p.state.over()) return;
  for (int m : near) {
    const Node& n = nodes_[m];
    if (m == candidate_parent || n.parent < 0 || n.parent == candidate_parent) continue;
    if (n.captured != p.captured || n.escaped != p.escaped) continue;
    if (is_ancestor(m, candidate_parent)) continue;
    if (try_rewire(candidate_parent, m)) ++stats_.rewires;
  }
}

bool TreePlanner::try_rewire(int new_parent, int m) {
  // The rewired node is reached by a straight move to where it is now (thesis: Steer(x_check,
  // x_P,near)), whatever its edge was.
  Node edge;
  edge.kind = EdgeKind::move;
  edge.target = nodes_[m].state.pursuer;
  GameState moved = steer(nodes_[new_parent].state, edge);
  if (moved.captured_mask() != nodes_[m].captured || moved.escaped_mask() != nodes_[m].escaped)
    return false;  // the new edge would change the capture set: another subtree's business

  const Outcome reference =
      settings_.rewire_rule == RewireRule::node ? nodes_[m].value.outcome : subtree_best(m);
  if (!upper_bound(moved).better_than(reference)) {
    ++stats_.bound_skips;
    return false;
  }
  std::optional<ValueResult> value = state_value_above(game_, moved, reference);
  ++stats_.value_evaluations;
  bool improves = value.has_value();

  if (!improves && settings_.rewire_rule == RewireRule::subtree) {
    // Re-steer the descendants tentatively, skipping every branch whose bound cannot beat the
    // old subtree's best; the first improvement decides.
    struct Pending {
      int node;
      GameState parent_state;
    };
    std::vector<Pending> stack;
    for (int c : nodes_[m].children) stack.push_back({c, moved});
    while (!stack.empty() && !improves) {
      Pending top = std::move(stack.back());
      stack.pop_back();
      GameState state = steer(top.parent_state, nodes_[top.node]);
      if (!upper_bound(state).better_than(reference)) {
        ++stats_.bound_skips;
        continue;
      }
      ++stats_.value_evaluations;
      if (state_value_above(game_, state, reference)) improves = true;
      for (int c : nodes_[top.node].children) stack.push_back({c, state});
    }
  }
  if (!improves) return false;

  const bool best_inside = best_ == m || is_ancestor(m, best_);
  rewires_.push_back({m, nodes_[m].parent, new_parent, nodes_[m].captured, nodes_[m].escaped,
                      nodes_[new_parent].captured, nodes_[new_parent].escaped});
  set_parent(m, new_parent);
  Node& n = nodes_[m];
  n.kind = EdgeKind::move;
  n.target = edge.target;
  n.chase_evader = -1;
  n.value = value ? std::move(*value) : state_value(game_, moved);
  n.state = std::move(moved);
  restate_subtree(m);
  if (best_inside || settings_.rewire_rule == RewireRule::node) {
    recompute_best();
  } else {
    std::vector<int> stack{m};
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      note_value(k);
      stack.insert(stack.end(), nodes_[k].children.begin(), nodes_[k].children.end());
    }
  }
  return true;
}

void TreePlanner::set_parent(int node, int parent) {
  auto& siblings = nodes_[nodes_[node].parent].children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), node));
  nodes_[node].parent = parent;
  nodes_[parent].children.push_back(node);
}

void TreePlanner::restate_subtree(int node) {
  // Every descendant is re-steered along its own edge and re-valued (thesis appendix B,
  // update_descendants): stored states always equal the path replayed from the root.
  std::vector<int> stack(nodes_[node].children.begin(), nodes_[node].children.end());
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    Node& child = nodes_[c];
    const Vec2 previous_position = child.state.pursuer;
    child.state = steer(nodes_[child.parent].state, child);
    child.value = state_value(game_, child.state);
    ++stats_.value_evaluations;
    const std::uint64_t captured = child.state.captured_mask();
    if (captured != child.captured) {
      --capture_set_count_[child.captured];
      ++capture_set_count_[captured];
      child.captured = captured;
    }
    child.escaped = child.state.escaped_mask();
    if (child.state.pursuer != previous_position) neighbors_->set(c, child.state.pursuer);
    stack.insert(stack.end(), child.children.begin(), child.children.end());
  }
}

std::vector<int> TreePlanner::path_to(int node) const {
  std::vector<int> path;
  for (int n = node; n >= 0; n = nodes_[n].parent) path.push_back(n);
  std::reverse(path.begin(), path.end());
  return path;
}

PlannerSummary TreePlanner::solve(const StopCondition& stop, const ProgressCallback& progress) {
  if (nodes_.empty()) setup();
  const Clock::time_point clock_start = Clock::now();
  const double offset = solved_seconds_;
  auto elapsed = [&] { return offset + seconds_since(clock_start); };
  double last_report = 0.0;
  auto report = [&](bool improved) {
    if (!progress) return;
    last_report = seconds_since(clock_start);
    progress({nodes_.size(), offset + last_report, nodes_[best_].value.outcome, improved});
  };
  report(true);
  PlannerSummary& summary = stats_;
  if (nodes_[0].state.over()) {
    summary.termination = PlannerSummary::Termination::game_over_at_start;
    summary.message = "the game is over at the start: nothing to plan";
  } else {
    while (!stop.reached(nodes_.size(), elapsed())) {
      const Outcome before = nodes_[best_].value.outcome;
      connect_sample(sample_position());
      if (nodes_[best_].value.outcome.better_than(before))
        report(true);
      else if (progress && seconds_since(clock_start) - last_report >= 0.1)
        report(false);
    }
    summary.message = stop.describe(nodes_.size(), elapsed());
    summary.termination = stop.reached(nodes_.size(), 0.0)
                              ? PlannerSummary::Termination::node_limit
                              : PlannerSummary::Termination::time_budget;
  }
  summary.nodes = nodes_.size();
  summary.seconds = solved_seconds_ = elapsed();
  summary.best = nodes_[best_].value.outcome;
  return summary;
}

}  // namespace sentinel
