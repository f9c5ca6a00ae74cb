"""The value of the game against the speed ratio k = vP / vE.

    python3 examples/sweep_k.py [OUTDIR]

For each k the built-in scenario is played with the one-by-one policy in the best order (V,
`sentinel value`) and planned with 300 tree nodes (`sentinel plan --nodes 300`). Writes
OUTDIR/sweep-k.png and OUTDIR/sweep-k.json.
"""
import json
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import sentinel

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "examples-output")
out.mkdir(parents=True, exist_ok=True)

base = sentinel.Scenario()
rows = []
for k in np.linspace(1.1, 2.5, 15):
    scenario = base.replace(k=float(k))  # the pursuer's speed becomes k * vE
    v = sentinel.value(scenario).value
    p = sentinel.plan(scenario, nodes=300, seed=1).value
    # The planner starts from the one-by-one policy and only keeps what improves on it.
    assert not v.better_than(p), (k, v, p)
    rows.append({"k": float(k), "value": [v.escapes, v.distance], "plan": [p.escapes, p.distance]})
    print(f"k = {k:.2f}: V {v.escapes} escapes, {v.distance:.4f} m; plan {p.escapes} escapes, "
          f"{p.distance:.4f} m")


def distances(key):
    # A game with an escape has no capture distance to plot: drawn as a gap.
    return [r[key][1] if r[key][0] == 0 and math.isfinite(r[key][1]) else math.nan for r in rows]


ks = [r["k"] for r in rows]
fig, ax = plt.subplots(figsize=(7, 4.5))
ax.plot(ks, distances("value"), "o-", label="V (one-by-one policy, best order)")
ax.plot(ks, distances("plan"), "s--", label="tree plan, 300 nodes")
ax.set_xlabel("speed ratio k = vP / vE")
ax.set_ylabel("closest capture distance (m)")
ax.set_title("Built-in scenario: value against k")
ax.grid(alpha=0.3)
ax.legend()
fig.savefig(out / "sweep-k.png", dpi=110, bbox_inches="tight")
(out / "sweep-k.json").write_text(json.dumps(rows, indent=1))
print("wrote", out / "sweep-k.png", out / "sweep-k.json")
