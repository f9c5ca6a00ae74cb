"""A vehicle of vanishing turn radius plans as the point pursuer does (issue 24's target).

    PYTHONPATH=build /usr/bin/python3 bench/vanishing_turn_radius.py [NODES]

Eight random games of the thesis arena (two and three evaders on the left edge, r = 0.1 m, a
random start and heading), each planned with NODES nodes (default 200) for seeds 1 to 5, by
the point pursuer and by a vehicle of turn radius 5e-4 m (1e-4 of the arena side). Prints the
vehicle's planned capture distance relative to the point's, per game over the seeds and over
all. The two trees differ (a vehicle samples a heading per node and its near radius follows
the law for three dimensions), so single runs differ by the anytime planner's spread; the mean
is the model's difference (docs/benchmarks.md "A vehicle").
"""
import math, sentinel, random, statistics, sys
NODES = int(sys.argv[1]) if len(sys.argv) > 1 else 200
rng = random.Random(5)
allgaps = []
for g in range(8):
    n = 2 + g % 2
    base = sentinel.Scenario().replace(
        pursuer=(2.5 + 2*rng.random(), 0.5+4*rng.random()), capture_radius=0.1,
        evaders=[(0.0, 5*rng.random()) for _ in range(n)], heading=(2*rng.random()-1)*math.pi)
    gaps = []
    for seed in range(1, 6):
        pp = sentinel.plan(base, nodes=NODES, seed=seed).value
        vp = sentinel.plan(base.replace(turn_radius=5e-4), nodes=NODES, seed=seed).value
        assert pp.escapes == vp.escapes == 0
        gaps.append((vp.distance - pp.distance) / pp.distance * 100)
    allgaps += gaps
    print(n, f"mean {statistics.mean(gaps):+.3f}%  min {min(gaps):+.3f}%  max {max(gaps):+.3f}%")
print(f"all: mean {statistics.mean(allgaps):+.3f}%, median |gap| {statistics.median(map(abs, allgaps)):.3f}%")
