"""Plan the built-in scenario, draw the plan, and check it by replaying it.

    python3 examples/plan_and_plot.py [OUTDIR]

Writes OUTDIR/plan.png (matplotlib), OUTDIR/plan-sentinel.png (Sentinel's own figure, as
`sentinel plot` draws it) and OUTDIR/plan.json (what `sentinel plan --json` prints).
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no window needed
import matplotlib.pyplot as plt

import sentinel

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "examples-output")
out.mkdir(parents=True, exist_ok=True)

scenario = sentinel.Scenario()  # the built-in SP2E case: 5 m arena, k = 1.5, two evaders
policy = sentinel.value(scenario)  # the one-by-one policy in the best order, from the start
plan = sentinel.plan(scenario, nodes=400, seed=1)
print("one-by-one policy:", policy.value)
print("plan (400 nodes): ", plan.value, "order", plan.order)
for c in plan.captures:
    print(f"  evader {c.evader} caught at t = {c.time:.3f} s, {c.distance:.4f} m from the safe house")

# Replaying the plan's own path gives its value: the same game, flown again.
replay = sentinel.simulate(waypoints=plan)
assert replay.value == plan.value, (replay.value, plan.value)
# The tree planner never does worse than the policy it starts from.
assert not policy.value.better_than(plan.value)

tr = plan.trajectory
print(f"trajectory: {tr.t.shape[0]} samples, pursuer {tr.pursuer.shape}, evaders {tr.evaders.shape}")

ax = sentinel.draw(plan)
ax.set_title(f"Sentinel plan, 400 nodes: closest capture {plan.value.distance:.4f} m")
ax.figure.savefig(out / "plan.png", dpi=110, bbox_inches="tight")
plt.close(ax.figure)
plan.figure(out / "plan-sentinel.png")
plan.save(out / "plan.json")
print("wrote", out / "plan.png", out / "plan-sentinel.png", out / "plan.json")
