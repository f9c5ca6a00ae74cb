"""What a turn radius costs: the same game planned for a pursuer of turn radius 0 to 1 m.

    python3 examples/turn_radius.py [OUTDIR]

The game is docs/scenarios/vehicle.yaml's: the built-in scenario (two evaders, k = 1.5) with a
0.1 m capture radius and the pursuer heading west, towards the edge the evaders enter by
(docs/model.md §7). For each turn radius ρ it computes V (the one-by-one policy with the Dubins
chase, best order) and a 500-node plan (seed 1); ρ = 0 is the pursuer that turns on the spot.

Writes OUTDIR/turn-radius.png (the plans for ρ = 0, 0.25, 0.5 and 1 m side by side),
OUTDIR/turn-radius-value.png (the planned value and V against ρ) and OUTDIR/turn-radius.json.
"""
import json
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import sentinel

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "examples-output")
out.mkdir(parents=True, exist_ok=True)

base = sentinel.Scenario().replace(capture_radius=0.1, heading=math.pi)  # west
NODES, SEED = 500, 1


def game(rho):
    return base.replace(turn_radius=rho if rho > 0 else None)


def text(outcome):
    if outcome.escapes:
        return f"{outcome.escapes} escape{'s' if outcome.escapes > 1 else ''}"
    return f"{outcome.distance:.3f} m"


rows, plans = [], {}
for rho in [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]:
    scenario = game(rho)
    v = sentinel.value(scenario).value
    p = sentinel.plan(scenario, nodes=NODES, seed=SEED)
    # The planner's root is the one-by-one policy, and it keeps only what improves on it.
    assert not v.better_than(p.value), (rho, v, p.value)
    # Replaying the plan's own legs gives its value (the vehicle flies its Dubins poses).
    assert sentinel.simulate(scenario, waypoints=p).value == p.value, rho
    if rho > 0:
        heading = p.trajectory.heading
        assert heading is not None and len(heading) == len(p.trajectory.t), rho
    plans[rho] = p
    rows.append({"turn_radius": rho, "value": [v.escapes, v.distance],
                 "plan": [p.value.escapes, p.value.distance]})
    print(f"rho = {rho:.2f} m: V {text(v)}, plan {text(p.value)}")

# The side-by-side figure: what the planner does as the pursuer's turns widen.
shown = [0.0, 0.25, 0.5, 1.0]
fig, axes = plt.subplots(1, len(shown), figsize=(4.2 * len(shown) + 1.6, 4.6), layout="constrained")
for ax, rho in zip(axes, shown):
    p = plans[rho]
    sentinel.draw(p, ax=ax, legend=rho == shown[-1])
    ax.set_title(("ρ = 0 (turns on the spot)" if rho == 0 else f"ρ = {rho:g} m") +
                 f"\nplan: {text(p.value)}", fontsize="medium")
fig.suptitle(f"The same game, {NODES}-node plans (seed {SEED}): 2 evaders, k = 1.5, r = 0.1 m, "
             "pursuer heading west")
fig.savefig(out / "turn-radius.png", dpi=100)


def distances(key):
    # A game with an escape has no capture distance: drawn as a gap, and marked below.
    return [r[key][1] if r[key][0] == 0 else math.nan for r in rows]


rhos = [r["turn_radius"] for r in rows]
fig, ax = plt.subplots(figsize=(7, 4.5), layout="constrained")
ax.plot(rhos, distances("value"), "o-", label="V (one-by-one policy, Dubins chase, best order)")
ax.plot(rhos, distances("plan"), "s--", label=f"tree plan, {NODES} nodes")
escaped = [r["turn_radius"] for r in rows if r["plan"][0] > 0]
if escaped:
    ax.plot(escaped, [0.0] * len(escaped), "^", color="black", label="the plan lets an evader escape")
escaped_v = [r["turn_radius"] for r in rows if r["value"][0] > 0]
if escaped_v:
    ax.plot(escaped_v, [0.02] * len(escaped_v), "v", color="grey", label="V lets an evader escape")
ax.set_xlabel("pursuer's minimum turn radius ρ (m)")
ax.set_ylabel("closest capture distance (m)")
ax.set_title("What the turn radius costs (vehicle.yaml's game)")
ax.set_ylim(bottom=-0.05)
ax.grid(alpha=0.3)
ax.legend(fontsize="small")
fig.savefig(out / "turn-radius-value.png", dpi=110)
(out / "turn-radius.json").write_text(json.dumps(rows, indent=1))
print("wrote", out / "turn-radius.png", out / "turn-radius-value.png", out / "turn-radius.json")
