"""Sentinel: one fast pursuer against several evaders (G. Lau, 2012), from Python.

The methods are the CLI's commands, their flags as keyword arguments (docs/python.md)::

    import sentinel
    scenario = sentinel.Scenario("game.yaml")          # or Scenario(), a dict, keywords
    plan = sentinel.plan(scenario, nodes=400, seed=7)  # as `sentinel plan game.yaml ...`
    plan.value                 # Outcome(escapes=0, distance=0.98...)
    plan.trajectory.pursuer    # (n, 2) float64, a read-only view
    plan.to_json()             # what `sentinel plan --json` prints
    sentinel.draw(plan)        # matplotlib

Every method returns a `Result`; bad input raises `InputError` naming the field, its value
and the rule (an unknown keyword: `KeywordError`, an InputError and a TypeError).
"""

import math as _math

from _sentinel import (  # noqa: F401  (re-exported)
    JSON_FORMAT,
    Capture,
    Escape,
    InputError,
    KeywordError,
    MapGrid,
    NumericalError,
    Outcome,
    Progress,
    Result,
    Scenario,
    map,
    optimize,
    plan,
    run,
    simulate,
    value,
)

__version__ = "0.1.0"

# `map` is left out of `from sentinel import *`, which would hide Python's own map();
# sentinel.map is the command's name all the same.
__all__ = [
    "JSON_FORMAT", "Capture", "Escape", "InputError", "KeywordError", "MapGrid", "NumericalError",
    "Outcome", "Progress", "Result", "Scenario", "draw", "optimize", "plan", "run", "simulate",
    "value",
]

# Player colours of the CLI's figures (src/plot/painter.hpp), so that a notebook's drawing and
# `sentinel plot`'s look alike.
_PURSUER = "#1f5fbf"
_EVADERS = ["#e08a0b", "#2a9d3f", "#7d4fb8", "#8c564b", "#8a8a1a", "#55708f", "#c06c84", "#1b7a7a"]


def _input_error(field, value, rule):
    error = InputError(f"{field} = {value}: {rule}")
    error.field, error.value, error.rule = field, str(value), rule
    return error


def draw(result, ax=None, *, label=None, linestyle="-", legend=True):
    """Draws a result's game with matplotlib: the arena, the safe house, every player's path,
    the waypoints and each capture and escape. Returns the axes.

    `ax`: the axes to draw on (a new figure's when None). `linestyle`: "--" draws a second
    result dashed over a first, as `sentinel plot --compare` does. The legend goes right of
    the axes, off the arena; save with bbox_inches="tight" when drawing on axes of your own.
    """
    import matplotlib.patches as patches
    import matplotlib.pyplot as plt

    if result.trajectory is None:
        raise _input_error("result", result.kind, "has no trajectory to draw (a map: result.grid)")
    if ax is None:
        # Room on the right for the legend, which stays off the arena (and its safe house).
        _, ax = plt.subplots(figsize=(8.5, 6), layout="constrained")
    scenario = result.scenario
    if ax.get_title() == "":
        ax.add_patch(patches.Rectangle((0, 0), scenario.width, scenario.height, fill=False,
                                       color="black", linewidth=1))
        ax.add_patch(patches.Circle(scenario.safe_center, scenario.safe_radius, color="#f1c40f",
                                    alpha=0.35, linewidth=0))
        ax.set_xlim(-0.02 * scenario.width, 1.02 * scenario.width)
        ax.set_ylim(-0.02 * scenario.height, 1.02 * scenario.height)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        v = result.value
        ax.set_title(f"{result.kind}: {v.escapes} escapes" +
                     (f", closest capture {v.distance:.4f} m" if v.distance != float("inf")
                      else ""))
    tr = result.trajectory
    name = f" ({label})" if label else ""
    ax.plot(tr.pursuer[:, 0], tr.pursuer[:, 1], linestyle, color=_PURSUER,
            label="pursuer" + name)
    for i, path in enumerate(tr.evaders):
        ax.plot(path[:, 0], path[:, 1], linestyle, color=_EVADERS[i % len(_EVADERS)],
                label=f"evader {i}" + name)
    if result.waypoints is not None and len(result.waypoints):
        ax.plot(result.waypoints[:, 0], result.waypoints[:, 1], "o", color=_PURSUER,
                markersize=3, alpha=0.6)
    if tr.heading is not None and len(tr.heading):
        # A vehicle (docs/model.md §7): an arrow along its heading at the start, as long as its
        # turn radius (a twentieth of the arena for a tiny one) so that the turn reads at a glance.
        length = max(scenario.turn_radius or 0.0, 0.05 * max(scenario.width, scenario.height))
        x, y = tr.pursuer[0]
        ax.annotate("", xy=(x + length * _math.cos(tr.heading[0]), y + length * _math.sin(tr.heading[0])),
                    xytext=(x, y), arrowprops=dict(arrowstyle="-|>", color=_PURSUER, linewidth=1.5),
                    annotation_clip=False)
    for c in result.captures:
        ax.plot(*c.point, "x", color="black", markersize=8)
    for e in result.escapes:
        ax.plot(*e.point, "*", color="black", markersize=9)
    if legend:
        # Outside the axes: inside, "best" only dodges lines, and the safe house (a patch on the
        # arena's edge) or a path ended up under it.
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                  fontsize="small")
    return ax
