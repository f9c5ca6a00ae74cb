// The evader model: Isaacs' target guarding against the pursuer's current position
// (docs/model.md §3, thesis §3.2 and appendix A). Every free evader, at every instant, plays the
// single-pursuer minimax strategy and ignores the other evaders. These are the innermost
// calls of everything Sentinel computes.
#pragma once

#include <optional>

#include "sentinel/geometry.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel {

/// What a free evader at e does against a pursuer at p.
struct EvaderIntent {
  /// The point the evader runs to: x* (the point of its dominance region nearest the safe
  /// house) when it can be caught, else the nearest point of D ∩ Xsafe.
  Vec2 target;
  /// True when the dominance region meets Xsafe: the evader reaches the safe house whatever
  /// the pursuer does, and keeps that ability for the rest of the game.
  bool escaping = false;
  /// The unit vector from the evader towards `target` (zero when it is there), computed from
  /// the target's offset in the model's own frame rather than from target − e, so that it
  /// stays accurate when the target is a hair from the evader (a pursuer grazing the capture
  /// radius shrinks D to a speck around e).
  Vec2 heading = Vec2::Zero();
  /// x* itself, even when the evader can escape (then it is inside the safe disk; d itself when
  /// d ∈ D), and the unit vector towards it. Its distance to the safe house, J, is a continuous
  /// function of the positions whose sign is the escape decision; the heading towards the
  /// escape point, in contrast, swings fast just after the onset (the lens D ∩ Xsafe grows as
  /// the square root of time), so the simulator follows x* up to the onset and finds the
  /// onset instant as an event.
  Vec2 nearest{0.0, 0.0};
  Vec2 nearest_heading = Vec2::Zero();
};

/// |x − p| − r − k|x − e|: non-negative exactly on the dominance region D(p, e) (thesis
/// appendix A, terminal condition ψ = |e − p| − r = 0 reached first by the evader).
double dominance_margin(const OneOnOne& game, const Vec2& p, const Vec2& e, const Vec2& x);

/// True when x ∈ D(p, e) = { x ∈ X : |x − p| − r ≥ k|x − e| }, with `tolerance` metres.
bool in_dominance_region(const OneOnOne& game, const Vec2& p, const Vec2& e, const Vec2& x,
                         double tolerance = 0.0);

/// ρ(u): distance from e to the boundary of D along the unit direction u, before clipping to
/// the arena (docs/model.md §3); +∞ where the region is unbounded (k = 1). Requires |e − p| > r.
double dominance_boundary_distance(const OneOnOne& game, const Vec2& p, const Vec2& e,
                                   const Vec2& u);

/// The evader's decision (docs/model.md §3 strategy, thesis eq. 3.35–3.36). Requires |e − p| > r
/// (otherwise the evader is already captured) and e ∈ X \ Xsafe.
EvaderIntent evader_intent(const OneOnOne& game, const Vec2& p, const Vec2& e);

/// evader_intent without the escape point: x* (`nearest`, `nearest_heading`) and the escape
/// decision are the same, but an evader that can escape gets x* as its `target` too. For
/// integrating an evader up to its escape onset, where only those are used (and the escape
/// point, a second search, would be wasted).
///
/// `warm`, when given, carries the x* search from one call to the next for the same evader
/// at nearby states (the stages of one integration step): a starting guess only, so the
/// result is the same to rounding with or without it, in fewer iterations (r > 0).
struct IntentWarmStart {
  double parameter = -1.0;  ///< the last answer's search parameter; < 0: none yet
};
EvaderIntent catchable_intent(const OneOnOne& game, const Vec2& p, const Vec2& e,
                              IntentWarmStart* warm = nullptr);

/// The closed-form one-on-one (SPSE) value: |x* − d| − rs when the evader can be caught,
/// nothing when it escapes.
std::optional<double> spse_value(const OneOnOne& game, const Vec2& p, const Vec2& e);

}  // namespace sentinel
