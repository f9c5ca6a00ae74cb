// Stop conditions: a small expression tree of limits, evaluated at every check.
#include "sentinel/stop_condition.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "sentinel/format.hpp"

namespace sentinel {

struct StopCondition::Node {
  enum class Kind { nodes, seconds, deadline, value, cancel, predicate, any, all };
  explicit Node(Kind k) : kind(k) {}
  Kind kind;
  std::size_t count = 0;
  double amount = 0.0;  ///< seconds or metres
  Clock::time_point instant{};
  const std::atomic<bool>* flag = nullptr;
  std::function<bool(const Effort&)> predicate;
  std::string name;
  std::shared_ptr<const Node> left, right;  ///< any, all
};

namespace {

using Node = StopCondition::Node;
using Kind = StopCondition::Node::Kind;

std::shared_ptr<const Node> leaf(Node node) {
  return std::make_shared<const Node>(std::move(node));
}

bool holds(const Node& n, const Effort& e) {
  switch (n.kind) {
    case Kind::nodes:
      return e.iterations >= n.count;
    case Kind::seconds:
      return e.seconds >= n.amount;
    case Kind::deadline:
      return (e.now ? *e.now : StopCondition::Clock::now()) >= n.instant;
    case Kind::value:
      return e.best && e.best->escapes == 0 && e.best->distance >= n.amount;
    case Kind::cancel:
      return n.flag->load(std::memory_order_relaxed);
    case Kind::predicate:
      return n.predicate(e);
    case Kind::any:
      return holds(*n.left, e) || holds(*n.right, e);
    case Kind::all:
      return holds(*n.left, e) && holds(*n.right, e);
  }
  return false;
}

/// The leaf that decides: for ||, the first that holds; for &&, the last one that made it hold.
const Node* deciding(const Node& n, const Effort& e) {
  if (n.kind == Kind::any) {
    if (const Node* l = deciding(*n.left, e)) return l;
    return deciding(*n.right, e);
  }
  if (n.kind == Kind::all) {
    const Node* l = deciding(*n.left, e);
    const Node* r = l ? deciding(*n.right, e) : nullptr;
    return r;
  }
  return holds(n, e) ? &n : nullptr;
}

template <class T, class Leaf>
std::optional<T> bound(const Node* n, Leaf&& of_leaf) {
  if (!n) return std::nullopt;
  if (n->kind == Kind::any || n->kind == Kind::all) {
    const std::optional<T> l = bound<T>(n->left.get(), of_leaf);
    const std::optional<T> r = bound<T>(n->right.get(), of_leaf);
    if (n->kind == Kind::any) {
      if (l && r) return std::min(*l, *r);
      return l ? l : r;
    }
    // Both must hold: time alone stops it only once both limits are past.
    if (l && r) return std::max(*l, *r);
    return std::nullopt;
  }
  return of_leaf(*n);
}

/// The condition without the limits that count a computation's own work; nullptr: never.
std::shared_ptr<const Node> external_of(const std::shared_ptr<const Node>& n,
                                        StopCondition::Clock::time_point start) {
  if (!n) return nullptr;
  switch (n->kind) {
    case Kind::nodes:
    case Kind::value:
      return nullptr;
    case Kind::seconds: {
      Node d{Kind::deadline};
      d.instant = start + std::chrono::duration_cast<StopCondition::Clock::duration>(
                              std::chrono::duration<double>(n->amount));
      d.amount = n->amount;  // (the budget it came from, for messages)
      return leaf(std::move(d));
    }
    case Kind::deadline:
    case Kind::cancel:
    case Kind::predicate:
      return n;
    case Kind::any: {
      auto l = external_of(n->left, start), r = external_of(n->right, start);
      if (!l) return r;
      if (!r) return l;
      Node both{Kind::any};
      both.left = l;
      both.right = r;
      return leaf(std::move(both));
    }
    case Kind::all: {
      // Both halves must hold; without one of them the inner computation is never told to
      // stop by this condition (the outer one still checks its own work between its parts).
      auto l = external_of(n->left, start), r = external_of(n->right, start);
      if (!l || !r) return nullptr;
      Node both{Kind::all};
      both.left = l;
      both.right = r;
      return leaf(std::move(both));
    }
  }
  return nullptr;
}

bool cancel_set(const Node* n) {
  if (!n) return false;
  if (n->kind == Kind::cancel) return n->flag->load(std::memory_order_relaxed);
  if (n->kind == Kind::any) return cancel_set(n->left.get()) || cancel_set(n->right.get());
  if (n->kind == Kind::all) return cancel_set(n->left.get()) && cancel_set(n->right.get());
  return false;
}

}  // namespace

const char* termination_name(Termination termination) {
  switch (termination) {
    case Termination::completed:
      return "completed";
    case Termination::node_limit:
      return "node_limit";
    case Termination::time_budget:
      return "time_budget";
    case Termination::value_reached:
      return "value_reached";
    case Termination::cancelled:
      return "cancelled";
    case Termination::stopped:
      return "stopped";
    case Termination::game_over_at_start:
      return "game_over_at_start";
  }
  return "completed";
}

StopCondition::StopCondition() = default;

StopCondition StopCondition::nodes(std::size_t count) {
  if (count == 0) return {};
  Node n{Kind::nodes};
  n.count = count;
  return StopCondition(leaf(std::move(n)));
}

StopCondition StopCondition::seconds(double budget) {
  assert(!(budget < 0.0));
  if (!(budget > 0.0)) return {};
  Node n{Kind::seconds};
  n.amount = budget;
  return StopCondition(leaf(std::move(n)));
}

StopCondition StopCondition::deadline(Clock::time_point when) {
  Node n{Kind::deadline};
  n.instant = when;
  return StopCondition(leaf(std::move(n)));
}

StopCondition StopCondition::value_at_least(double distance) {
  Node n{Kind::value};
  n.amount = distance;
  return StopCondition(leaf(std::move(n)));
}

StopCondition StopCondition::cancelled(const std::atomic<bool>& flag) {
  Node n{Kind::cancel};
  n.flag = &flag;
  return StopCondition(leaf(std::move(n)));
}

StopCondition StopCondition::when(std::function<bool(const Effort&)> predicate, std::string name) {
  assert(predicate);
  Node n{Kind::predicate};
  n.predicate = std::move(predicate);
  n.name = std::move(name);
  return StopCondition(leaf(std::move(n)));
}

StopCondition operator||(const StopCondition& a, const StopCondition& b) {
  if (!a.node_) return b;
  if (!b.node_) return a;
  StopCondition::Node n{Kind::any};
  n.left = a.node_;
  n.right = b.node_;
  return StopCondition(leaf(std::move(n)));
}

StopCondition operator&&(const StopCondition& a, const StopCondition& b) {
  // "Never" and anything is never.
  if (!a.node_ || !b.node_) return {};
  StopCondition::Node n{Kind::all};
  n.left = a.node_;
  n.right = b.node_;
  return StopCondition(leaf(std::move(n)));
}

bool StopCondition::reached(const Effort& effort) const {
  return node_ && holds(*node_, effort);
}

Termination StopCondition::termination(const Effort& effort) const {
  const Node* n = node_ ? deciding(*node_, effort) : nullptr;
  if (!n) return Termination::completed;
  switch (n->kind) {
    case Kind::nodes:
      return Termination::node_limit;
    case Kind::seconds:
    case Kind::deadline:
      return Termination::time_budget;
    case Kind::value:
      return Termination::value_reached;
    case Kind::cancel:
      return Termination::cancelled;
    default:
      return Termination::stopped;
  }
}

std::string StopCondition::describe(const Effort& effort) const {
  const Node* n = node_ ? deciding(*node_, effort) : nullptr;
  if (!n) return "running";
  switch (n->kind) {
    case Kind::nodes:
      return "node limit reached (" + std::to_string(effort.iterations) +
             " >= " + std::to_string(n->count) + ")";
    case Kind::seconds:
      return "time budget spent (" + format_number(n->amount) + " s)";
    case Kind::deadline:
      return n->amount > 0.0 ? "time budget spent (" + format_number(n->amount) + " s)"
                             : "deadline reached";
    case Kind::value:
      return "value reached (" + format_number(effort.best->distance) +
             " m >= " + format_number(n->amount) + " m, no escape)";
    case Kind::cancel:
      return "cancelled";
    default:
      return "stopped (" + n->name + ")";
  }
}

std::optional<double> StopCondition::time_limit() const {
  return bound<double>(node_.get(), [](const Node& n) -> std::optional<double> {
    if (n.kind == Kind::seconds) return n.amount;
    return std::nullopt;
  });
}

std::optional<StopCondition::Clock::time_point> StopCondition::deadline_limit() const {
  return bound<Clock::time_point>(node_.get(),
                                  [](const Node& n) -> std::optional<Clock::time_point> {
                                    if (n.kind == Kind::deadline) return n.instant;
                                    return std::nullopt;
                                  });
}

std::optional<std::size_t> StopCondition::node_limit() const {
  return bound<std::size_t>(node_.get(), [](const Node& n) -> std::optional<std::size_t> {
    if (n.kind == Kind::nodes) return n.count;
    return std::nullopt;
  });
}

bool StopCondition::cancel_requested() const {
  return cancel_set(node_.get());
}

StopCondition StopCondition::external(Clock::time_point start) const {
  return StopCondition(external_of(node_, start));
}

bool StopCondition::can_stop() const {
  return node_ != nullptr;
}

double seconds_since(StopCondition::Clock::time_point start) {
  return std::chrono::duration<double>(StopCondition::Clock::now() - start).count();
}

}  // namespace sentinel
