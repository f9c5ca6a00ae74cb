#!/usr/bin/env python3
"""Writes the benchmark scenarios in bench/scenarios/ (standard library only).

The YAML files are the source of truth; this script is how they were made, kept so that
the set can be extended the same way. Every evader position comes from random.Random(seed)
with the seed written in SPECS below, drawn on an interval of the entry boundary (the
boundary points with x <= W/2), parametrised by arc length s from (W/2, 0) along the bottom
edge to (0, 0), up the left edge to (0, H) and along the top edge to (W/2, H):

    thesis arena (5 x 5):        s in [0, 10]     (left edge is s in [2.5, 7.5])
    large arena (2000 x 1000):   s in [0, 3000]   (left edge is s in [1000, 2000])

Usage: bench/generate_scenarios.py [--check]   (--check: only compare with the files)
"""
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "scenarios")

THESIS = dict(W=5.0, H=5.0, house=(5.0, 2.5, 1.25), ve=1.0, digits=2, min_gap=0.15)
LARGE = dict(W=2000.0, H=1000.0, house=(2000.0, 500.0, 250.0), digits=0, min_gap=40.0,
             vp=30.0, time_limit=1000.0)

WEST, NORTH = 3.14159265, 1.57079633  # rad: the headings the vehicles start with

# name, arena, n, k (thesis) or evader speed (large), r, pursuer, arc interval, seed, note,
# and for a Dubins vehicle (docs/model.md §7) its (heading, turn radius)
SPECS = [
    # --- 2 evaders
    ("e02_k1.0_r0.0_thesis", THESIS, 2, 1.0, 0.0, (4.0, 2.5), (2.5, 7.5), 4,
     "k = 1 knife edge, r = 0 (half-plane regions), both evaders low on the left edge"),
    ("e02_k1.0_r0.2_thesis", THESIS, 2, 1.0, 0.2, (4.0, 2.5), (2.5, 7.5), 2,
     "k = 1 with a capture radius (unbounded oval); one evader escapes"),
    ("e02_k1.2_r0.5_thesis", THESIS, 2, 1.2, 0.5, (3.5, 2.5), (0.0, 10.0), 3,
     "slow pursuer, large capture radius, one evader on the bottom edge"),
    ("e02_k1.5_r0.0_thesis_a", THESIS, 2, 1.5, 0.0, (3.5, 2.5), None, None,
     "the built-in scenario (README), Apollonius circles, closed-form x*"),
    ("e02_k1.5_r0.0_thesis_b", THESIS, 2, 1.5, 0.0, (3.0, 4.0), (0.0, 10.0), 5,
     "both evaders high on the left edge, pursuer high at (3, 4)"),
    ("e02_k2.0_r0.2_thesis", THESIS, 2, 2.0, 0.2, (3.5, 2.5), (0.0, 10.0), 6,
     "fast pursuer, evaders on the top edge: the tree hardly beats the root"),
    # --- 3 evaders (capture subtrees start here)
    ("e03_k1.0_r0.5_thesis", THESIS, 3, 1.0, 0.5, (4.0, 2.5), (2.5, 7.5), 7,
     "k = 1, 3 evaders: capture subtrees at the knife edge"),
    ("e03_k1.2_r0.2_thesis", THESIS, 3, 1.2, 0.2, (3.5, 2.5), (0.0, 10.0), 8,
     "slow pursuer, small radius; one evader escapes"),
    ("e03_k1.5_r0.0_thesis", THESIS, 3, 1.5, 0.0, (3.5, 2.5), (0.0, 10.0), 9,
     "mid grid, r = 0, evaders on the bottom and left edges"),
    ("e03_k2.0_r0.5_thesis", THESIS, 3, 2.0, 0.5, (3.0, 1.0), (0.0, 10.0), 10,
     "fast pursuer, large radius, pursuer low at (3, 1)"),
    # --- 5 evaders
    ("e05_k1.0_r0.5_thesis", THESIS, 5, 1.0, 0.5, (4.0, 2.5), (3.5, 6.5), 11,
     "k = 1, 5 evaders bunched mid left edge"),
    ("e05_k1.2_r0.2_thesis", THESIS, 5, 1.2, 0.2, (3.5, 2.5), (1.5, 8.5), 12,
     "slow pursuer, oval regions, 5! orders; one evader escapes"),
    ("e05_k1.5_r0.0_thesis", THESIS, 5, 1.5, 0.0, (3.5, 2.5), (0.0, 10.0), 13,
     "evaders all over the entry boundary; one escapes"),
    ("e05_k2.0_r0.5_thesis", THESIS, 5, 2.0, 0.5, (3.0, 3.5), (0.0, 10.0), 14,
     "fast pursuer, large radius, pursuer at (3, 3.5)"),
    # --- 10 evaders
    ("e10_k1.0_r0.5_thesis", THESIS, 10, 1.0, 0.5, (4.0, 2.5), (3.5, 6.5), 15,
     "k = 1, 10 evaders on the left edge: all caught only thanks to r"),
    ("e10_k1.5_r0.2_thesis", THESIS, 10, 1.5, 0.2, (3.5, 2.5), (2.0, 8.0), 16,
     "10 evaders, oval regions, V beyond exhaustive order search"),
    ("e10_k2.0_r0.0_thesis", THESIS, 10, 2.0, 0.0, (3.5, 2.5), (0.0, 10.0), 17,
     "10 evaders all over the entry boundary; one escapes"),
    ("e10_k2.0_r0.5_thesis", THESIS, 10, 2.0, 0.5, (3.0, 2.5), (1.0, 9.0), 18,
     "10 evaders, fast pursuer, large radius"),
    # --- 20 evaders
    ("e20_k1.2_r0.5_thesis", THESIS, 20, 1.2, 0.5, (4.0, 2.5), (3.0, 7.0), 21,
     "20 evaders on the left edge, slow pursuer, oval regions"),
    ("e20_k1.5_r0.0_thesis", THESIS, 20, 1.5, 0.0, (3.5, 2.5), (3.0, 7.0), 19,
     "20 evaders on the left edge, r = 0: closest capture near 0"),
    ("e20_k2.0_r0.2_thesis", THESIS, 20, 2.0, 0.2, (3.5, 2.5), (3.0, 7.0), 21,
     "20 evaders on the left edge, fast pursuer: the costliest V"),
    # --- large arena (UAV scale): pursuer 30 m/s
    ("e02_k2.0_r0_large", LARGE, 2, 15.0, 0.0, (1500.0, 500.0), (0.0, 3000.0), 22,
     "UAV scale (2 s step), r = 0, evaders on bottom and top edges"),
    ("e03_k1.5_r40_large", LARGE, 3, 20.0, 40.0, (1500.0, 500.0), (0.0, 3000.0), 23,
     "UAV scale, 40 m capture radius, evaders on the top edge"),
    ("e05_k1.2_r100_large", LARGE, 5, 25.0, 100.0, (1600.0, 500.0), (1000.0, 2000.0), 24,
     "UAV scale, slow pursuer, 100 m radius, evaders on the left edge"),
    ("e10_k2.0_r100_large", LARGE, 10, 15.0, 100.0, (1400.0, 500.0), (500.0, 2500.0), 25,
     "UAV scale, 10 evaders, 100 m radius"),
    # --- Dubins vehicles (issue 24): a heading and a minimum turn radius rho
    ("e02_k1.5_r0.1_thesis_rho0.1", THESIS, 2, 1.5, 0.1, (3.5, 2.5), None, None,
     "docs/scenarios/vehicle.yaml's game with rho = 0.1 m: a small turn radius", (WEST, 0.1)),
    ("e02_k1.5_r0.1_thesis_rho0.25", THESIS, 2, 1.5, 0.1, (3.5, 2.5), None, None,
     "vehicle.yaml's game with rho = 0.25 m: V barely catches both", (WEST, 0.25)),
    ("e03_k1.5_r0.1_thesis_rho0.5", THESIS, 3, 1.5, 0.1, (3.5, 2.5), (0.0, 10.0), 9,
     "3 evaders on the bottom and left edges, rho = 0.5 m, heading west", (WEST, 0.5)),
    ("e03_k2.0_r0.2_thesis_rho1", THESIS, 3, 2.0, 0.2, (3.5, 2.5), (2.5, 7.5), 26,
     "fast vehicle heading north, rho = 1 m (a fifth of the arena)", (NORTH, 1.0)),
    ("e05_k1.5_r0.2_thesis_rho0.25", THESIS, 5, 1.5, 0.2, (3.5, 2.5), (1.5, 8.5), 27,
     "5 evaders, rho = 0.25 m, heading west", (WEST, 0.25)),
    ("e03_k1.5_r40_large_rho150", LARGE, 3, 20.0, 40.0, (1500.0, 500.0), (0.0, 3000.0), 23,
     "e03_k1.5_r40_large flown by a fixed-wing UAV: rho = 150 m, heading west", (WEST, 150.0)),
    ("e05_k1.5_r100_large_rho150", LARGE, 5, 20.0, 100.0, (1600.0, 500.0), (1000.0, 2000.0), 24,
     "e05_k1.2_r100_large's evaders, slower (k = 1.5), against a fixed-wing UAV: rho = 150 m",
     (WEST, 150.0)),
]

BUILTIN_EVADERS = [(0.0, 4.0), (0.0, 1.0)]  # README's built-in scenario


def entry_point(s, W, H):
    a = W / 2
    if s <= a:
        return (a - s, 0.0)
    s -= a
    if s <= H:
        return (0.0, s)
    return (s - H, H)


def evaders(arena, n, interval, seed):
    if interval is None:
        return list(BUILTIN_EVADERS)
    rng = random.Random(seed)
    lo, hi = interval
    scale = arena["W"] if arena is LARGE else 1.0
    ss = []
    while len(ss) < n:  # rejection keeps evaders min_gap apart along the boundary
        s = round(rng.uniform(lo, hi), arena["digits"])
        if all(abs(s - t) >= arena["min_gap"] for t in ss):
            ss.append(s)
    del scale
    return [entry_point(s, arena["W"], arena["H"]) for s in sorted(ss)]


def num(x, digits):
    return f"{x:.{max(digits, 1)}f}"


def render(spec):
    name, arena, n, kv, r, p, interval, seed, note, *vehicle = spec
    d = arena["digits"]
    if arena is LARGE:
        vp, ve = arena["vp"], kv
    else:
        vp, ve = kv, arena["ve"]
    E = evaders(arena, n, interval, seed)
    assert len(E) == n, name
    cx, cy, rs = arena["house"]
    where = ("README built-in" if interval is None
             else f"seed {seed}, entry arc s in [{interval[0]:g}, {interval[1]:g}]")
    lines = [
        f"# {name}: {n} evaders, k = {vp / ve:g}, r = {r:g}, "
        f"{'large arena' if arena is LARGE else 'thesis arena'}",
        f"# {note}",
        f"# Evaders: {where}. Generated by bench/generate_scenarios.py.",
        f"arena: {{width: {num(arena['W'], d)}, height: {num(arena['H'], d)}}}",
        f"safe_house: {{center: [{num(cx, d)}, {num(cy, d)}], radius: {num(rs, 2)}}}",
        f"pursuer: {{position: [{num(p[0], d)}, {num(p[1], d)}], speed: {vp:g}, "
        f"capture_radius: {r:g}"
        + (f", heading: {vehicle[0][0]:.8f}, turn_radius: {vehicle[0][1]:g}" if vehicle else "")
        + "}",
        "evaders:",
        f"  speed: {ve:g}",
        "  positions:",
    ]
    lines += [f"    - [{num(x, d)}, {num(y, d)}]" for x, y in E]
    if "time_limit" in arena:
        lines.append(f"simulation: {{time_limit: {arena['time_limit']:g}}}")
    return "\n".join(lines) + "\n"


def main():
    check = "--check" in sys.argv[1:]
    os.makedirs(OUT, exist_ok=True)
    stale = []
    for spec in SPECS:
        path = os.path.join(OUT, spec[0] + ".yaml")
        text = render(spec)
        if check:
            if not os.path.exists(path) or open(path).read() != text:
                stale.append(path)
        else:
            with open(path, "w") as f:
                f.write(text)
    if stale:
        sys.exit("differ from the generator: " + ", ".join(stale))


if __name__ == "__main__":
    main()
