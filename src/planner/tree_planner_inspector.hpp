// White-box access to a TreePlanner for its tests (planner_test.cpp, replan_test.cpp): the
// nodes with their game states, the rewire log, the radii, and Steer itself, none of which is
// part of the planner's interface. A test checks the planner's rules against brute force with
// them (every node's state re-steered along its path, every rewire's improvement).
#pragma once

#include "sentinel/planner.hpp"

namespace sentinel {

class TreePlannerInspector {
 public:
  using Node = TreePlanner::Node;
  using Rewire = TreePlanner::Rewire;

  // (Tests only: the inspector may refresh a planner it was handed as const.)
  explicit TreePlannerInspector(const TreePlanner& planner)
      : p_(const_cast<TreePlanner&>(planner)) {}

  const std::vector<Node>& nodes() const { return p_.nodes_; }
  const std::vector<Rewire>& rewires() const { return p_.rewires_; }
  int best_node() const { return p_.best_; }
  std::vector<int> path_to(int node) const { return p_.path_to(node); }
  GameState steer(const GameState& parent_state, const Node& node) const {
    return p_.steer(parent_state, node);
  }
  void refresh_all() { p_.refresh_all(); }
  double near_radius() const { return p_.near_radius(); }
  double spacing() const { return p_.spacing(); }
  const GameConstants& game() const { return p_.game_; }

 private:
  TreePlanner& p_;
};

}  // namespace sentinel
