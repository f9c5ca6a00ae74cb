"""The tree planner against the optimal-control solution (thesis chapter 5, Fig. 5.3).

    python3 examples/planner_vs_collocation.py [OUTDIR]

Plans the built-in scenario, polishes the plan by collocation (`optimize --init plan`), and
solves from the straight one-by-one chase (`optimize --init straight`). Every solution's value
is its exact re-simulation. Writes OUTDIR/compare.png (plan solid, polish dashed) and
OUTDIR/compare.json.
"""
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import sentinel

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "examples-output")
out.mkdir(parents=True, exist_ok=True)

scenario = sentinel.Scenario()
plan = sentinel.plan(scenario, nodes=300, seed=1)
polished = sentinel.optimize(scenario, init="plan", nodes=300, seed=1)
straight = sentinel.optimize(scenario, init="straight")
rows = {}
for name, r in (("plan", plan), ("polished", polished), ("straight", straight)):
    rows[name] = {"escapes": r.value.escapes, "distance": r.value.distance, "method": r.method}
    print(f"{name:9s} {r.method:12s} {r.value}")
for s in polished["optimization"]["solves"]:
    print(f"  order {s['order']} from the {s['guess']} guess: Ipopt {s['status']}, "
          f"{s['iterations']} iterations, NLP {s['objective']:.5f} m, {s['seconds']:.2f} s")
# Polishing never reports less than the plan it started from (docs/optimal_control.md).
assert not plan.value.better_than(polished.value), (plan.value, polished.value)

ax = sentinel.draw(plan, label="tree")
sentinel.draw(polished, ax, label="collocation", linestyle="--")
ax.set_title(f"tree {plan.value.distance:.4f} m, polished {polished.value.distance:.4f} m")
ax.figure.savefig(out / "compare.png", dpi=110, bbox_inches="tight")
plt.close(ax.figure)
(out / "compare.json").write_text(json.dumps(rows, indent=1))
print("wrote", out / "compare.png", out / "compare.json")
