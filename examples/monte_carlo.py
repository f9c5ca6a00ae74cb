"""A closed-loop Monte Carlo study (thesis chapter 6, docs/closed-loop.md).

    python3 examples/monte_carlo.py [OUTDIR] [TRIALS]

The robot case (`sentinel run`'s built-in, thesis Fig. 6.4) is planned once, then flown by
simulated robots under noisy motion capture TRIALS times (default 12, seeds 1, 2, ...): open
loop, as the thesis flew it, and replanning once a second. Writes OUTDIR/monte-carlo.png (the
distributions of the achieved capture distance) and OUTDIR/monte-carlo.json.
"""
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import sentinel

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "examples-output")
trials = int(sys.argv[2]) if len(sys.argv) > 2 else 12
out.mkdir(parents=True, exist_ok=True)

scenario = sentinel.Scenario.robot()
plan = sentinel.plan(scenario, nodes=200, seed=1)
print("planned:", plan.value)
studies = {
    "open loop": sentinel.run(scenario, plan=plan, trials=trials),
    "replanning at 1 Hz": sentinel.run(scenario, plan=plan, trials=trials, replan_hz=1,
                                       replan_nodes=50),
}
summary = {}
fig, ax = plt.subplots(figsize=(7, 4.5))
achieved = {name: [o["distance"] for o in run["trials"]["outcomes"] if o["escapes"] == 0]
            for name, run in studies.items()}
everything = [d for ds in achieved.values() for d in ds]
bins = np.linspace(min(everything), max(everything), 25) if everything else 10
for name, run in studies.items():
    t = run["trials"]
    summary[name] = {"median": t["median"], "p5": t["p5"], "p95": t["p95"],
                     "escape_rate": t["escape_rate"], "outcomes": t["outcomes"]}
    print(f"{name}: median {t['median']['distance']:.4f} m, 5th percentile "
          f"{t['p5']['distance']:.4f} m, escape rate {t['escape_rate']:.2f}")
    ax.hist(achieved[name], bins=bins, alpha=0.6, label=name)
ax.axvline(plan.value.distance, color="black", linestyle=":", label="the plan's value")
ax.set_xlabel("achieved closest capture distance (m)")
ax.set_ylabel("trials")
ax.set_title(f"Robot case, {trials} noise seeds")
ax.legend()
fig.savefig(out / "monte-carlo.png", dpi=110, bbox_inches="tight")
(out / "monte-carlo.json").write_text(json.dumps(summary, indent=1))
print("wrote", out / "monte-carlo.png", out / "monte-carlo.json")
