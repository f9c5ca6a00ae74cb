// StopCondition, from its documentation (src/game/include/sentinel/stop_condition.hpp and
// docs/architecture.md "Stopping"): each part alone, composed with || and &&, the part that a
// run's Termination names, the words describe() gives, the limits a computation reads from a
// condition, and what external() hands an inner computation.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <string>

#include "sentinel/game_state.hpp"
#include "sentinel/stop_condition.hpp"

namespace sentinel {
// A named namespace, not an anonymous one: unit tests are compiled in unity batches, where
// helpers of several test files share a translation unit.
namespace stop_condition_test {

using Clock = StopCondition::Clock;
using std::chrono::milliseconds;
using std::chrono::seconds;

Effort at_iterations(std::size_t iterations) {
  Effort e;
  e.iterations = iterations;
  return e;
}
Effort at_seconds(double s) {
  Effort e;
  e.seconds = s;
  return e;
}
Effort at_instant(Clock::time_point now) {
  Effort e;
  e.now = now;
  return e;
}
Effort with_best(int escapes, double distance) {
  Effort e;
  e.best = Outcome{escapes, distance};
  return e;
}
/// Effort far along on every count: what a condition that cannot stop must still not stop at.
Effort far_along() {
  Effort e;
  e.iterations = 1'000'000'000;
  e.seconds = 1e9;
  e.best = Outcome{0, 1e9};
  e.now = Clock::now() + std::chrono::hours(24 * 365);
  return e;
}

// ----- The default condition -------------------------------------------------------------

// "Never stops by itself: a computation under it runs to its natural end."
TEST(StopConditionDefault, NeverStopsAndHasNoLimits) {
  const StopCondition never;
  EXPECT_FALSE(never.reached(Effort{}));
  EXPECT_FALSE(never.reached(far_along()));
  EXPECT_EQ(never.termination(far_along()), Termination::completed);
  EXPECT_EQ(never.describe(far_along()), "running");
  EXPECT_FALSE(never.time_limit());
  EXPECT_FALSE(never.deadline_limit());
  EXPECT_FALSE(never.node_limit());
  EXPECT_FALSE(never.cancel_requested());
  EXPECT_FALSE(never.can_stop());
}

// ----- Each part alone -------------------------------------------------------------------

// "Once `count` iterations are done." At the count, not one after it.
TEST(StopConditionParts, NodesStopsOnceTheCountIsDone) {
  const StopCondition stop = StopCondition::nodes(300);
  EXPECT_FALSE(stop.reached(at_iterations(299)));
  EXPECT_TRUE(stop.reached(at_iterations(300)));
  EXPECT_TRUE(stop.reached(at_iterations(301)));
  EXPECT_EQ(stop.termination(at_iterations(299)), Termination::completed);
  EXPECT_EQ(stop.termination(at_iterations(300)), Termination::node_limit);
  EXPECT_EQ(stop.node_limit(), std::optional<std::size_t>(300));
  EXPECT_FALSE(stop.time_limit());
  EXPECT_TRUE(stop.can_stop());
}

// "0: never."
TEST(StopConditionParts, ZeroNodesMeansNever) {
  const StopCondition stop = StopCondition::nodes(0);
  EXPECT_FALSE(stop.reached(Effort{}));
  EXPECT_FALSE(stop.reached(far_along()));
  EXPECT_FALSE(stop.node_limit());
  EXPECT_FALSE(stop.can_stop());
}

// "Once the computation has run `budget` seconds (its own clock, Effort::seconds)": the
// effort's seconds, not the wall clock.
TEST(StopConditionParts, SecondsStopsOnTheComputationsOwnClock) {
  const StopCondition stop = StopCondition::seconds(2.0);
  EXPECT_FALSE(stop.reached(at_seconds(1.999)));
  EXPECT_TRUE(stop.reached(at_seconds(2.0)));
  EXPECT_TRUE(stop.reached(at_seconds(5.0)));
  EXPECT_EQ(stop.termination(at_seconds(2.0)), Termination::time_budget);
  EXPECT_EQ(stop.time_limit(), std::optional<double>(2.0));
  EXPECT_FALSE(stop.node_limit());
  EXPECT_FALSE(stop.deadline_limit());
  EXPECT_TRUE(stop.can_stop());
}

// "0: never."
TEST(StopConditionParts, ZeroSecondsMeansNever) {
  const StopCondition stop = StopCondition::seconds(0.0);
  EXPECT_FALSE(stop.reached(Effort{}));
  EXPECT_FALSE(stop.reached(far_along()));
  EXPECT_FALSE(stop.time_limit());
  EXPECT_FALSE(stop.can_stop());
}

// "At the instant `when`", judged at Effort::now when given, else now.
TEST(StopConditionParts, DeadlineStopsAtItsInstant) {
  const Clock::time_point t0 = Clock::now();
  const StopCondition stop = StopCondition::deadline(t0 + seconds(10));
  EXPECT_FALSE(stop.reached(at_instant(t0)));
  EXPECT_FALSE(stop.reached(at_instant(t0 + seconds(10) - milliseconds(1))));
  EXPECT_TRUE(stop.reached(at_instant(t0 + seconds(10))));
  EXPECT_EQ(stop.termination(at_instant(t0 + seconds(11))), Termination::time_budget);
  EXPECT_EQ(stop.deadline_limit(), std::optional<Clock::time_point>(t0 + seconds(10)));
  EXPECT_FALSE(stop.time_limit());  // a deadline is no running time
  EXPECT_TRUE(stop.can_stop());
}

// "(none: now)": without Effort::now the steady clock decides. A deadline an hour ago has
// passed and one an hour ahead has not, on any machine.
TEST(StopConditionParts, DeadlineWithoutAnInstantIsJudgedNow) {
  const Clock::time_point now = Clock::now();
  EXPECT_TRUE(StopCondition::deadline(now - std::chrono::hours(1)).reached(Effort{}));
  EXPECT_FALSE(StopCondition::deadline(now + std::chrono::hours(1)).reached(Effort{}));
}

// "Once the best outcome has no escape and its closest capture is at least `distance`."
TEST(StopConditionParts, ValueAtLeastNeedsNoEscapeAndTheDistance) {
  const StopCondition stop = StopCondition::value_at_least(0.5);
  EXPECT_FALSE(stop.reached(Effort{}));  // no best outcome yet
  EXPECT_FALSE(stop.reached(with_best(0, 0.49)));
  EXPECT_TRUE(stop.reached(with_best(0, 0.5)));
  EXPECT_TRUE(stop.reached(with_best(0, 0.6)));
  EXPECT_FALSE(stop.reached(with_best(1, 3.0)));  // far out, but someone escaped
  EXPECT_EQ(stop.termination(with_best(0, 0.6)), Termination::value_reached);
  // It counts nothing of time or nodes.
  EXPECT_FALSE(stop.time_limit());
  EXPECT_FALSE(stop.node_limit());
  EXPECT_TRUE(stop.can_stop());
}

// "Once `flag` is set": read at every check, so a flag set after the condition was made counts.
TEST(StopConditionParts, CancelledStopsOnceItsFlagIsSet) {
  std::atomic<bool> flag{false};
  const StopCondition stop = StopCondition::cancelled(flag);
  EXPECT_TRUE(stop.can_stop());
  EXPECT_FALSE(stop.reached(far_along()));
  EXPECT_FALSE(stop.cancel_requested());
  flag = true;
  EXPECT_TRUE(stop.reached(Effort{}));
  EXPECT_TRUE(stop.cancel_requested());
  EXPECT_EQ(stop.termination(Effort{}), Termination::cancelled);
  EXPECT_EQ(stop.describe(Effort{}), "cancelled");
  flag = false;
  EXPECT_FALSE(stop.reached(Effort{}));
}

// "Once `predicate` returns true", which sees the effort; termination `stopped`, and the
// name "says what it is in messages".
TEST(StopConditionParts, WhenStopsOnItsPredicateAndNamesIt) {
  const StopCondition stop =
      StopCondition::when([](const Effort& e) { return e.iterations >= 7 && e.seconds >= 1.0; },
                          "seven after a second");
  Effort e;
  e.iterations = 7;
  EXPECT_FALSE(stop.reached(e));
  e.seconds = 1.0;
  EXPECT_TRUE(stop.reached(e));
  EXPECT_EQ(stop.termination(e), Termination::stopped);
  EXPECT_NE(stop.describe(e).find("seven after a second"), std::string::npos) << stop.describe(e);
  EXPECT_TRUE(stop.can_stop());
  EXPECT_FALSE(stop.time_limit());
  EXPECT_FALSE(stop.node_limit());
  EXPECT_FALSE(stop.cancel_requested());
}

// ----- Composition ----------------------------------------------------------------------

TEST(StopConditionComposition, OrStopsWhenEitherDoes) {
  const StopCondition stop = StopCondition::nodes(10) || StopCondition::seconds(2.0);
  EXPECT_FALSE(stop.reached(Effort{}));
  EXPECT_TRUE(stop.reached(at_iterations(10)));
  EXPECT_TRUE(stop.reached(at_seconds(2.0)));
  EXPECT_EQ(stop.termination(at_iterations(10)), Termination::node_limit);
  EXPECT_EQ(stop.termination(at_seconds(2.0)), Termination::time_budget);
}

TEST(StopConditionComposition, AndStopsOnlyWhenBothDo) {
  const StopCondition stop = StopCondition::nodes(10) && StopCondition::seconds(2.0);
  EXPECT_FALSE(stop.reached(at_iterations(10)));
  EXPECT_FALSE(stop.reached(at_seconds(2.0)));
  Effort both;
  both.iterations = 10;
  both.seconds = 2.0;
  EXPECT_TRUE(stop.reached(both));
  EXPECT_NE(stop.termination(both), Termination::completed);
}

// A never-stopping part changes nothing in an || and makes an && never stop.
TEST(StopConditionComposition, NeverIsTheIdentityOfOrAndAbsorbsAnd) {
  const StopCondition never;
  EXPECT_TRUE((never || StopCondition::nodes(3)).reached(at_iterations(3)));
  EXPECT_TRUE((StopCondition::nodes(3) || never).reached(at_iterations(3)));
  EXPECT_TRUE((StopCondition::nodes(3) || never).can_stop());
  EXPECT_FALSE((never || never).can_stop());
  EXPECT_FALSE((StopCondition::nodes(3) && never).reached(far_along()));
  EXPECT_FALSE((StopCondition::nodes(0) && StopCondition::nodes(3)).reached(far_along()));
}

// docs/architecture.md's example: (nodes || seconds || value) || cancel || cancel, and && nested
// inside ||: every part still stops it on its own terms.
TEST(StopConditionComposition, NestedExpressionsStopByEveryPart) {
  std::atomic<bool> ctrl_c{false}, newer_plan{false};
  const StopCondition stop = (StopCondition::nodes(5000) || StopCondition::seconds(2.0) ||
                              StopCondition::value_at_least(1.2)) ||
                             StopCondition::cancelled(ctrl_c) ||
                             (StopCondition::nodes(100) && StopCondition::cancelled(newer_plan));
  EXPECT_FALSE(stop.reached(Effort{}));
  EXPECT_EQ(stop.termination(at_iterations(5000)), Termination::node_limit);
  EXPECT_EQ(stop.termination(at_seconds(2.5)), Termination::time_budget);
  EXPECT_EQ(stop.termination(with_best(0, 1.3)), Termination::value_reached);
  // The && part: neither half alone.
  newer_plan = true;
  EXPECT_FALSE(stop.reached(at_iterations(99)));
  EXPECT_TRUE(stop.reached(at_iterations(100)));
  newer_plan = false;
  ctrl_c = true;
  EXPECT_EQ(stop.termination(Effort{}), Termination::cancelled);
}

// Two different flags in one || chain (Ctrl-C and "a newer plan", as docs/architecture.md
// composes them): each stops it alone. A past bug kept only the first flag in Release builds.
TEST(StopConditionComposition, TwoCancelFlagsInOneChainBothStopIt) {
  std::atomic<bool> first{false}, second{false};
  const StopCondition stop = StopCondition::nodes(1000) || StopCondition::cancelled(first) ||
                             StopCondition::cancelled(second);
  EXPECT_FALSE(stop.reached(Effort{}));
  EXPECT_FALSE(stop.cancel_requested());

  second = true;  // the second alone
  EXPECT_TRUE(stop.reached(Effort{}));
  EXPECT_TRUE(stop.cancel_requested());
  EXPECT_EQ(stop.termination(Effort{}), Termination::cancelled);

  second = false;
  first = true;  // the first alone
  EXPECT_TRUE(stop.reached(Effort{}));
  EXPECT_TRUE(stop.cancel_requested());
  EXPECT_EQ(stop.termination(Effort{}), Termination::cancelled);

  // And both survive external(), which is what an inner computation watches.
  first = false;
  second = true;
  const StopCondition inner = stop.external(Clock::now());
  EXPECT_TRUE(inner.reached(Effort{}));
  EXPECT_TRUE(inner.cancel_requested());
}

// ----- Termination and words ---------------------------------------------------------------

// "Which part stops it at `effort` (the first that holds, left to right)."
TEST(StopConditionTermination, TheFirstHoldingPartLeftToRightNamesIt) {
  std::atomic<bool> flag{true};
  Effort all_hold;
  all_hold.iterations = 10;
  all_hold.seconds = 3.0;
  all_hold.best = Outcome{0, 2.0};
  const StopCondition nodes = StopCondition::nodes(10), secs = StopCondition::seconds(1.0),
                      value = StopCondition::value_at_least(1.0),
                      cancel = StopCondition::cancelled(flag),
                      when = StopCondition::when([](const Effort&) { return true; }, "always");
  EXPECT_EQ((nodes || secs || value || cancel || when).termination(all_hold),
            Termination::node_limit);
  EXPECT_EQ((secs || nodes).termination(all_hold), Termination::time_budget);
  EXPECT_EQ((value || nodes).termination(all_hold), Termination::value_reached);
  EXPECT_EQ((cancel || value).termination(all_hold), Termination::cancelled);
  EXPECT_EQ((when || cancel).termination(all_hold), Termination::stopped);
  // A part that does not hold is passed over.
  EXPECT_EQ((StopCondition::nodes(11) || cancel).termination(all_hold), Termination::cancelled);
  // Nesting does not change the left-to-right order.
  EXPECT_EQ((StopCondition::nodes(11) || (value || nodes)).termination(all_hold),
            Termination::value_reached);
  EXPECT_EQ(((StopCondition::nodes(11) || when) || nodes).termination(all_hold),
            Termination::stopped);
}

// "of `a && b`, which holds only when both do, the part of `b` that holds".
TEST(StopConditionTermination, AnAndIsNamedByItsRightHalf) {
  std::atomic<bool> newer_plan{true};
  const StopCondition guarded = StopCondition::nodes(100) && StopCondition::cancelled(newer_plan);
  EXPECT_EQ(guarded.termination(at_iterations(100)), Termination::cancelled);
  EXPECT_EQ(guarded.termination(at_iterations(99)), Termination::completed);
  Effort both = at_iterations(10);
  both.seconds = 2.0;
  EXPECT_EQ((StopCondition::nodes(10) && StopCondition::seconds(2.0)).termination(both),
            Termination::time_budget);
  EXPECT_EQ((StopCondition::seconds(2.0) && StopCondition::nodes(10)).termination(both),
            Termination::node_limit);
  // Inside an || chain, an && that does not hold is passed over like any part.
  EXPECT_EQ(((StopCondition::nodes(11) && StopCondition::seconds(1.0)) || StopCondition::nodes(10))
                .termination(both),
            Termination::node_limit);
}

// The names the JSON writes (docs/json.md "stats").
TEST(StopConditionTermination, NamesAreTheJsonOnes) {
  EXPECT_STREQ(termination_name(Termination::completed), "completed");
  EXPECT_STREQ(termination_name(Termination::node_limit), "node_limit");
  EXPECT_STREQ(termination_name(Termination::time_budget), "time_budget");
  EXPECT_STREQ(termination_name(Termination::value_reached), "value_reached");
  EXPECT_STREQ(termination_name(Termination::cancelled), "cancelled");
  EXPECT_STREQ(termination_name(Termination::stopped), "stopped");
  EXPECT_STREQ(termination_name(Termination::game_over_at_start), "game_over_at_start");
}

// "node limit reached (300 >= 300)", "time budget spent (2 s)", "deadline reached",
// "cancelled", "value reached (0.6 m >= 0.5 m, no escape)", "stopped (NAME)", or "running".
TEST(StopConditionDescribe, WordsAreTheDocumentedOnes) {
  std::atomic<bool> flag{true};
  EXPECT_EQ(StopCondition::nodes(300).describe(at_iterations(300)),
            "node limit reached (300 >= 300)");
  EXPECT_EQ(StopCondition::seconds(2.0).describe(at_seconds(2.1)), "time budget spent (2 s)");
  EXPECT_EQ(StopCondition::cancelled(flag).describe(Effort{}), "cancelled");
  EXPECT_EQ(StopCondition::value_at_least(0.5).describe(with_best(0, 0.6)),
            "value reached (0.6 m >= 0.5 m, no escape)");
  EXPECT_EQ(StopCondition::nodes(300).describe(at_iterations(299)), "running");
  // The words follow the part that termination() names.
  EXPECT_EQ((StopCondition::nodes(301) || StopCondition::seconds(2.0)).describe([] {
    Effort e = at_seconds(2.0);
    e.iterations = 300;
    return e;
  }()),
            "time budget spent (2 s)");
  EXPECT_EQ(StopCondition::deadline(Clock::now()).describe(at_instant(Clock::now() + seconds(1))),
            "deadline reached");
  EXPECT_EQ(StopCondition::when([](const Effort&) { return true; }, "user asked").describe({}),
            "stopped (user asked)");
  // A seconds budget that external() turned into a deadline keeps its words.
  const Clock::time_point start = Clock::now();
  EXPECT_EQ(StopCondition::seconds(2.0).external(start).describe(at_instant(start + seconds(3))),
            "time budget spent (2 s)");
}

// ----- Limits a computation reads ---------------------------------------------------------

// "the shortest `seconds` of an || chain"; "None when time alone never stops it".
TEST(StopConditionLimits, TimeLimitIsTheShortestOfAnOrChain) {
  EXPECT_EQ((StopCondition::seconds(3.0) || StopCondition::nodes(5) ||
             StopCondition::seconds(1.5) || StopCondition::seconds(2.0))
                .time_limit(),
            std::optional<double>(1.5));
  EXPECT_FALSE((StopCondition::nodes(5) || StopCondition::value_at_least(1.0)).time_limit());
}

// "The running time after which the condition holds whatever else happens": under && time
// alone stops it only when every half has a time limit, and then at the later one.
TEST(StopConditionLimits, TimeLimitOfAndIsTheLaterOneOrNone) {
  EXPECT_FALSE((StopCondition::seconds(1.0) && StopCondition::nodes(5)).time_limit());
  EXPECT_EQ((StopCondition::seconds(1.0) && StopCondition::seconds(3.0)).time_limit(),
            std::optional<double>(3.0));
  EXPECT_EQ(((StopCondition::seconds(1.0) || StopCondition::nodes(5)) &&
             (StopCondition::seconds(4.0) || StopCondition::seconds(2.0)))
                .time_limit(),
            std::optional<double>(2.0));
  // Sanity of the semantics: at that time it does hold.
  const StopCondition both = StopCondition::seconds(1.0) && StopCondition::seconds(3.0);
  EXPECT_FALSE(both.reached(at_seconds(2.9)));
  EXPECT_TRUE(both.reached(at_seconds(3.0)));
}

TEST(StopConditionLimits, DeadlineLimitIsTheEarliestOfAnOrChain) {
  const Clock::time_point t0 = Clock::now();
  EXPECT_EQ((StopCondition::deadline(t0 + seconds(9)) || StopCondition::nodes(5) ||
             StopCondition::deadline(t0 + seconds(4)))
                .deadline_limit(),
            std::optional<Clock::time_point>(t0 + seconds(4)));
  EXPECT_FALSE((StopCondition::deadline(t0) && StopCondition::nodes(5)).deadline_limit());
  EXPECT_EQ((StopCondition::deadline(t0 + seconds(1)) && StopCondition::deadline(t0 + seconds(2)))
                .deadline_limit(),
            std::optional<Clock::time_point>(t0 + seconds(2)));
  // A relative budget is not a deadline.
  EXPECT_FALSE(StopCondition::seconds(1.0).deadline_limit());
}

// "The smallest node count that stops it whatever else happens."
TEST(StopConditionLimits, NodeLimitIsTheSmallestOfAnOrChainAndNeedsBothHalvesOfAnd) {
  EXPECT_EQ((StopCondition::nodes(800) || StopCondition::seconds(1.0) || StopCondition::nodes(300))
                .node_limit(),
            std::optional<std::size_t>(300));
  EXPECT_FALSE((StopCondition::nodes(300) && StopCondition::value_at_least(1.0)).node_limit());
  EXPECT_EQ((StopCondition::nodes(300) && StopCondition::nodes(500)).node_limit(),
            std::optional<std::size_t>(500));
}

// "Whether some cancel flag that stops it on its own (in an || chain) is set now."
TEST(StopConditionLimits, CancelRequestedOnlyForAFlagThatStopsItOnItsOwn) {
  std::atomic<bool> flag{true};
  EXPECT_TRUE((StopCondition::nodes(5) || StopCondition::cancelled(flag)).cancel_requested());
  // Under && the flag alone does not stop it.
  EXPECT_FALSE((StopCondition::nodes(5) && StopCondition::cancelled(flag)).cancel_requested());
  // Other parts holding are no cancel request.
  std::atomic<bool> unset{false};
  const StopCondition stop = StopCondition::nodes(1) || StopCondition::cancelled(unset);
  EXPECT_TRUE(stop.reached(at_iterations(1)));
  EXPECT_FALSE(stop.cancel_requested());
}

// ----- What an inner computation gets: external(start) --------------------------------------

// "without the limits that count this computation's own work (nodes, seconds, value)" — but a
// seconds budget is "turned into deadlines from `start` first".
TEST(StopConditionExternal, DropsNodesAndValue) {
  const Clock::time_point start = Clock::now();
  const StopCondition inner =
      (StopCondition::nodes(5) || StopCondition::value_at_least(0.1)).external(start);
  EXPECT_FALSE(inner.can_stop());
  Effort e = far_along();
  e.now = start;  // (no deadline anyway)
  EXPECT_FALSE(inner.reached(e));
  EXPECT_FALSE(inner.node_limit());
}

TEST(StopConditionExternal, TurnsSecondsIntoADeadlineFromStart) {
  const Clock::time_point start = Clock::now() - seconds(100);  // an outer run begun long ago
  const StopCondition inner = StopCondition::seconds(2.0).external(start);
  EXPECT_TRUE(inner.can_stop());
  EXPECT_FALSE(inner.time_limit());  // its own running time no longer counts
  ASSERT_TRUE(inner.deadline_limit());
  EXPECT_EQ(*inner.deadline_limit(), start + seconds(2));
  // The inner computation's own clock says nothing: it stops at the outer one's deadline.
  Effort e = at_instant(start + milliseconds(1999));
  e.seconds = 1e6;
  EXPECT_FALSE(inner.reached(e));
  EXPECT_TRUE(inner.reached(at_instant(start + seconds(2))));
  EXPECT_EQ(inner.termination(at_instant(start + seconds(2))), Termination::time_budget);
}

TEST(StopConditionExternal, KeepsCancelFlagsPredicatesAndDeadlines) {
  const Clock::time_point start = Clock::now();
  std::atomic<bool> flag{false};
  std::atomic<int> asked{0};
  const StopCondition outer =
      StopCondition::nodes(3) || StopCondition::cancelled(flag) ||
      StopCondition::when([&asked](const Effort&) { return asked.load() > 0; }, "asked") ||
      StopCondition::deadline(start + seconds(50)) || StopCondition::seconds(10.0);
  const StopCondition inner = outer.external(start);
  EXPECT_TRUE(inner.can_stop());
  Effort now = at_instant(start);
  now.iterations = 1000;  // nodes are gone
  now.seconds = 1000.0;   // and so is the relative budget, as such
  EXPECT_FALSE(inner.reached(now));
  // The earlier of the kept deadline and the one made from seconds(10).
  EXPECT_EQ(inner.deadline_limit(), std::optional<Clock::time_point>(start + seconds(10)));
  EXPECT_EQ(inner.termination(at_instant(start + seconds(10))), Termination::time_budget);
  asked = 1;
  EXPECT_EQ(inner.termination(now), Termination::stopped);
  asked = 0;
  flag = true;
  EXPECT_EQ(inner.termination(now), Termination::cancelled);
  EXPECT_TRUE(inner.cancel_requested());
}

// "An `a && b` half of which counts only this computation's work is dropped whole."
TEST(StopConditionExternal, DropsAnAndWhoseHalfCountsOwnWork) {
  std::atomic<bool> flag{true};
  const Clock::time_point start = Clock::now();
  EXPECT_FALSE(
      (StopCondition::nodes(5) && StopCondition::cancelled(flag)).external(start).can_stop());
  // An && of two parts the inner computation can judge is kept.
  const StopCondition kept =
      (StopCondition::cancelled(flag) && StopCondition::seconds(1.0)).external(start);
  EXPECT_TRUE(kept.can_stop());
  EXPECT_FALSE(kept.reached(at_instant(start)));
  EXPECT_TRUE(kept.reached(at_instant(start + seconds(1))));
}

// ----- can_stop ----------------------------------------------------------------------------

// "Whether the condition can ever hold (false for the default, never-stopping one)."
TEST(StopConditionCanStop, TrueForEveryPartThatCanHold) {
  std::atomic<bool> flag{false};
  EXPECT_TRUE(StopCondition::nodes(1).can_stop());
  EXPECT_TRUE(StopCondition::seconds(0.5).can_stop());
  EXPECT_TRUE(StopCondition::deadline(Clock::now()).can_stop());
  EXPECT_TRUE(StopCondition::value_at_least(0.0).can_stop());
  EXPECT_TRUE(StopCondition::cancelled(flag).can_stop());
  EXPECT_TRUE(StopCondition::when([](const Effort&) { return false; }, "never true").can_stop());
  EXPECT_TRUE((StopCondition::nodes(0) || StopCondition::cancelled(flag)).can_stop());
  EXPECT_FALSE((StopCondition::nodes(0) || StopCondition::seconds(0.0)).can_stop());
}

}  // namespace stop_condition_test
}  // namespace sentinel
