"""Bad input raises sentinel.InputError (a ValueError) naming the argument as given, with its
value and the rule, and the CLI's message with the keyword in place of the flag; an unknown
keyword is a sentinel.KeywordError, an InputError and a TypeError, naming it and listing the
allowed ones; an argument left at None takes the command's default."""

import json
import math

import numpy as np
import pytest

from conftest import SCENARIOS, sentinel

BASE = dict(width=5, height=5, pursuer=(3.5, 2.5), pursuer_speed=1.5,
            evaders=[(0.5, 1), (0.5, 4)], evader_speed=1.0)


def _raise(f):
    with pytest.raises(sentinel.InputError) as info:
        f()
    e = info.value
    assert isinstance(e, ValueError)
    assert isinstance(e.field, str) and isinstance(e.value, str) and isinstance(e.rule, str)
    return e


def test_input_error_is_a_value_error():
    assert issubclass(sentinel.InputError, ValueError)
    assert issubclass(sentinel.NumericalError, ArithmeticError)


# (id, call, field, value, a piece of the rule)
CASES = [
    ("negative speed", lambda: sentinel.Scenario(**{**BASE, "pursuer_speed": -1}),
     "pursuer_speed", "-1", "> 0"),
    ("evader in safe house", lambda: sentinel.Scenario(**{**BASE, "evaders": [(4.8, 2.5)]}),
     "evaders[0]", "[4.8, 2.5]", "safe house"),
    ("evaders[1] out of arena",
     lambda: sentinel.Scenario(**{**BASE, "evaders": [(0.5, 1), (7, 1)]}),
     "evaders[1]", "[7, 1]", "arena"),
    ("replace negative radius", lambda: sentinel.Scenario().replace(capture_radius=-0.1),
     "capture_radius", "-0.1", ">= 0"),
    ("replace k below 1", lambda: sentinel.Scenario().replace(k=0.5), "k", "0.5", "1"),
    ("missing required keyword", lambda: sentinel.Scenario(width=5, height=5),
     "pursuer", "missing", "required"),
    ("nodes=-1", lambda: sentinel.plan(nodes=-1), "nodes", "-1", "whole number"),
    ("nodes=2.5", lambda: sentinel.plan(nodes=2.5), "nodes", "2.5", "whole number"),
    ("nodes=True", lambda: sentinel.plan(nodes=True), "nodes", "True", "whole number"),
    ("nodes='5'", lambda: sentinel.plan(nodes="5"), "nodes", "'5'", "whole number"),
    ("nodes=0 alone", lambda: sentinel.plan(nodes=0), "nodes", "0", "node limit"),
    ("time_budget=-1", lambda: sentinel.plan(time_budget=-1), "time_budget", "-1", ">= 0"),
    ("time_budget=nan", lambda: sentinel.plan(time_budget=math.nan), "time_budget", "nan",
     ">= 0"),
    ("epsilon=0", lambda: sentinel.plan(nodes=10, epsilon=0), "epsilon", "0", "> 0"),
    ("rewire=x", lambda: sentinel.plan(nodes=10, rewire="x"), "rewire", "x", "subtree or node"),
    ("gamma=-1", lambda: sentinel.plan(nodes=10, gamma=-1), "gamma", "-1", ">= 0"),
    ("min_spacing=inf", lambda: sentinel.plan(nodes=10, min_spacing=math.inf), "min_spacing",
     "inf", ">= 0"),
    ("seed=-1", lambda: sentinel.plan(nodes=10, seed=-1), "seed", "-1", "whole number"),
    ("seed too big", lambda: sentinel.plan(nodes=10, seed=2 ** 64), "seed",
     str(2 ** 64), "whole number"),
    ("threads=1.0", lambda: sentinel.plan(nodes=10, threads=1.0), "threads", "1.0",
     "whole number"),
    ("snapshots decreasing", lambda: sentinel.plan(nodes=100, snapshots=[50, 40]), "snapshots",
     "[50, 40]", "increasing"),
    ("snapshots beyond nodes", lambda: sentinel.plan(nodes=100, snapshots=[500]), "snapshots",
     "500", "more nodes"),
    ("progress not callable", lambda: sentinel.plan(nodes=10, progress=3), "progress", "3",
     "callable"),
    ("init=x", lambda: sentinel.optimize(init="x"), "init", "x", "plan"),
    ("sharpness=0", lambda: sentinel.optimize(sharpness=0), "sharpness", "0", "> 0"),
    ("sharpness<0", lambda: sentinel.optimize(sharpness=-5), "sharpness", "-5", "> 0"),
    ("intervals=0", lambda: sentinel.optimize(intervals=0), "intervals", "0", "whole number"),
    ("optimize nodes with straight", lambda: sentinel.optimize(init="straight", nodes=5),
     "nodes", "5", "plan"),
    ("vary=bogus", lambda: sentinel.map(vary="bogus", grid=3), "vary", "bogus", "pursuer"),
    ("vary evader out of range", lambda: sentinel.map(vary="evader:5", grid=3), "vary", None,
     None),
    ("grid=1", lambda: sentinel.map(grid=1), "grid", "1", "2 to 1000"),
    ("grid=(1, 3)", lambda: sentinel.map(grid=(1, 3)), "grid", None, "2 to 1000"),
    ("grid='3y3'", lambda: sentinel.map(grid="3y3"), "grid", "3y3", None),
    ("method=x", lambda: sentinel.map(grid=3, method="x"), "method", "x", "value"),
    ("map nodes with value", lambda: sentinel.map(grid=3, nodes=5), "nodes", "5", "plan"),
    ("dropout=2", lambda: sentinel.run(dropout=2), "dropout", "2", "probability"),
    ("noise=-1", lambda: sentinel.run(noise=-1), "noise", "-1", None),
    ("control_rate=0", lambda: sentinel.run(control_rate=0), "control_rate", "0", None),
    ("replan_nodes=1", lambda: sentinel.run(replan_nodes=1), "replan_nodes", "1", None),
    ("trials=0", lambda: sentinel.run(trials=0), "trials", "0", "whole number"),
    ("replan_background without replanning", lambda: sentinel.run(replan_background=True),
     "replan_background", "True", "replan_hz"),
    ("replan_background=1", lambda: sentinel.run(replan_hz=1, replan_background=1),
     "replan_background", "1", "True or False"),
    ("threads without trials", lambda: sentinel.run(threads=2), "threads", "2", "trials"),
    ("run policy kind", lambda: sentinel.run(evader_policies=["0=bogus"]), "evader_policies",
     "0=bogus", "KIND"),
    ("run policy index", lambda: sentinel.run(evader_policies=["7=straight"]),
     "evader_policies", "7=straight", "index"),
    ("run policy dict", lambda: sentinel.run(evader_policies={0: "sideways"}),
     "evader_policies", "0=sideways", "KIND"),
    ("simulate policies not a list", lambda: sentinel.simulate(None, [[1, 1]],
                                                              evader_policies="0=straight"),
     "evader_policies", None, "list"),
    ("order repeats", lambda: sentinel.simulate(None, [[1, 1]], order=[0, 0]), "order", None,
     "exactly once"),
    ("order too short", lambda: sentinel.simulate(None, [[1, 1]], order=[1]), "order", None,
     "exactly once"),
    ("order out of range", lambda: sentinel.simulate(None, [[1, 1]], order=[0, 2]), "order",
     None, "exactly once"),
    ("waypoint outside arena", lambda: sentinel.simulate(None, [[1, 1], [10, 1]]),
     "waypoints[1]", "[10, 1]", "arena"),
    ("waypoint not a point", lambda: sentinel.simulate(None, [[1, 1, 1]]), None, None, None),
    ("waypoints with nan", lambda: sentinel.simulate(None, np.array([[1.0, np.nan]])),
     "waypoints[0][1]", "nan", "must be a finite number"),
    ("missing scenario file", lambda: sentinel.value("/nonexistent/game.yaml"),
     "scenario file", "/nonexistent/game.yaml", "cannot be read"),
    ("missing result file", lambda: sentinel.Result.load("/nonexistent/r.json"), None,
     "/nonexistent/r.json", None),
    ("scenario not a scenario", lambda: sentinel.value(42), "scenario", "42", "Scenario"),
    ("figure extension", lambda: sentinel.value().figure("/tmp/not-written.bmp"), "path",
     "/tmp/not-written.bmp", ".png"),
    ("figure kind", lambda: sentinel.value().figure("/tmp/not-written.png", kind="bogus"),
     "kind", "bogus", "plan"),
]


@pytest.mark.parametrize("call,field,value,rule", [c[1:] for c in CASES],
                         ids=[c[0] for c in CASES])
def test_bad_input_raises_input_error(call, field, value, rule):
    e = _raise(call)
    if field is not None:
        assert e.field == field
    if value is not None:
        assert e.value == value
    if rule is not None:
        assert rule in e.rule
    # the message names field, value and rule
    assert e.field in str(e)
    assert e.rule in str(e)


def test_bad_dict_names_the_schema_field():
    d = sentinel.Scenario().to_dict()
    d["pursuer"]["speed"] = -1
    for call in (lambda: sentinel.Scenario(d), lambda: sentinel.Scenario.from_dict(d),
                 lambda: sentinel.value(d), lambda: sentinel.plan(d, nodes=10)):
        e = _raise(call)
        assert (e.field, e.value) == ("pursuer.speed", "-1")
    d = sentinel.Scenario().to_dict()
    d["evaders"]["positions"][1] = [9, 1]
    e = _raise(lambda: sentinel.Scenario(d))
    assert e.field == "evaders.positions[1]"
    d = sentinel.Scenario().to_dict()
    d["arena"]["depth"] = 3
    e = _raise(lambda: sentinel.Scenario(d))
    assert "depth" in e.field


def test_bad_scenario_file_names_the_field_like_cli(cli, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("arena: {width: 5.0, height: 5.0}\n"
                    "pursuer: {position: [3.5, 2.5], speed: -1}\n"
                    "evaders: {speed: 1.0, positions: [[0.0, 4.0], [0.0, 1.0]]}\n")
    msg = cli.error("value", path)
    e = _raise(lambda: sentinel.Scenario(path))
    assert (e.field, e.value) == ("pursuer.speed", "-1")
    assert str(e) == msg


# CLI flags and their keywords; message parity: the CLI's message with the keyword in place
# of the flag.
PARITY = [
    (["plan", "--nodes", "-1"], lambda: sentinel.plan(nodes=-1), {"--nodes": "nodes"}),
    (["plan", "--nodes", "2.5"], lambda: sentinel.plan(nodes=2.5), {"--nodes": "nodes"}),
    (["plan", "--nodes", "0"], lambda: sentinel.plan(nodes=0),
     {"--nodes N": "nodes=N", "--time-budget S": "time_budget=S", "--nodes": "nodes"}),
    (["plan", "--time-budget", "-1"], lambda: sentinel.plan(time_budget=-1),
     {"--time-budget": "time_budget"}),
    (["plan", "--epsilon", "0"], lambda: sentinel.plan(epsilon=0), {"--epsilon": "epsilon"}),
    (["plan", "--rewire", "x"], lambda: sentinel.plan(rewire="x"), {"--rewire": "rewire"}),
    (["plan", "--connect-candidates", "-2"], lambda: sentinel.plan(connect_candidates=-2),
     {"--connect-candidates": "connect_candidates"}),
    (["optimize", "--init", "x"], lambda: sentinel.optimize(init="x"), {"--init": "init"}),
    (["optimize", "--sharpness", "0"], lambda: sentinel.optimize(sharpness=0),
     {"--sharpness": "sharpness"}),
    (["optimize", "--intervals", "0"], lambda: sentinel.optimize(intervals=0),
     {"--intervals": "intervals"}),
    (["optimize", "--max-iterations", "0"], lambda: sentinel.optimize(max_iterations=0),
     {"--max-iterations": "max_iterations"}),
    (["map", "--vary", "bogus"], lambda: sentinel.map(vary="bogus"), {"--vary": "vary"}),
    (["map", "--grid", "1"], lambda: sentinel.map(grid=1), {"--grid": "grid"}),
    (["map", "--grid", "1x3"], lambda: sentinel.map(grid="1x3"), {"--grid": "grid"}),
    (["map", "--method", "x"], lambda: sentinel.map(method="x"), {"--method": "method"}),
    (["run", "--dropout", "2"], lambda: sentinel.run(dropout=2), {"--dropout": "dropout"}),
    (["run", "--latency", "20"], lambda: sentinel.run(latency=20), {"--latency": "latency"}),
    (["run", "--control-rate", "0"], lambda: sentinel.run(control_rate=0),
     {"--control-rate": "control_rate"}),
    (["run", "--replan-hz", "100"], lambda: sentinel.run(replan_hz=100),
     {"--replan-hz": "replan_hz"}),
    (["run", "--evader-policy", "0=bogus"], lambda: sentinel.run(evader_policies=["0=bogus"]),
     {"--evader-policy": "evader_policies"}),
    (["plan", "--time-budget", "0"], lambda: sentinel.plan(time_budget=0),
     {"--nodes N": "nodes=N", "--time-budget S": "time_budget=S",
      "--time-budget": "time_budget"}),
    (["plan", "--threads", "2000"], lambda: sentinel.plan(threads=2000),
     {"--threads": "threads"}),
    (["map", "--grid", "3", "--method", "plan", "--time-budget", "0"],
     lambda: sentinel.map(grid=3, method="plan", time_budget=0),
     {"--time-budget": "time_budget"}),
    (["map", "--grid", "3", "--nodes", "5"], lambda: sentinel.map(grid=3, nodes=5),
     {"--method plan": 'method="plan"', "--nodes": "nodes"}),
    (["optimize", "--nodes", "0"], lambda: sentinel.optimize(nodes=0), {"--nodes": "nodes"}),
    (["optimize", "--init", "straight", "--nodes", "5"],
     lambda: sentinel.optimize(init="straight", nodes=5),
     {"--init plan": 'init="plan"', "--nodes": "nodes"}),
    (["run", "--replan-nodes", "1"], lambda: sentinel.run(replan_nodes=1),
     {"--replan-nodes": "replan_nodes"}),
    (["run", "--trials", "0"], lambda: sentinel.run(trials=0), {"--trials": "trials"}),
    (["run", "--threads", "2"], lambda: sentinel.run(threads=2),
     {"--trials N": "trials=N", "--trials": "trials", "--threads": "threads"}),
]


@pytest.mark.parametrize("args,call,names", PARITY, ids=[" ".join(p[0]) for p in PARITY])
def test_message_is_the_clis_with_the_keyword(cli, args, call, names):
    msg = cli.error(*args)
    for flag, keyword in names.items():
        msg = msg.replace(flag, keyword)
    e = _raise(call)
    assert str(e) == msg


def test_unknown_keyword_is_a_type_error():
    for call in (lambda: sentinel.plan(nodez=5), lambda: sentinel.value(None, seed=1),
                 lambda: sentinel.optimize(node=5), lambda: sentinel.run(trial=2),
                 lambda: sentinel.map(grids=3), lambda: sentinel.simulate(None, [[1, 1]], sed=1),
                 lambda: sentinel.Scenario(widht=5), lambda: sentinel.Scenario().replace(x=1)):
        with pytest.raises(TypeError):
            call()


def test_keywords_are_keyword_only():
    with pytest.raises(TypeError):
        sentinel.plan(None, 100)
    with pytest.raises(TypeError):
        sentinel.map(None, "pursuer")


def test_whole_numbers_accept_numpy_integers(cli, same_document):
    r = sentinel.plan(nodes=np.int64(120), seed=np.uint8(3))
    doc = cli.json("plan", "--nodes", 120, "--seed", 3)
    same_document(json.loads(r.to_json()), doc)


def test_reals_accept_ints_and_numpy_floats():
    a = sentinel.plan(nodes=60, epsilon=np.float64(0.5), gamma=2)
    b = sentinel.plan(nodes=60, epsilon=0.5, gamma=2.0)
    assert json.loads(a.to_json())["waypoints"] == json.loads(b.to_json())["waypoints"]


def test_numpy_float_is_not_a_whole_number():
    e = _raise(lambda: sentinel.plan(nodes=np.float64(100.0)))
    assert e.field == "nodes"


# ---------------------------------------------------------- None takes the command's default

def test_none_keywords_take_plan_defaults(cli, same_document):
    r = sentinel.plan(None, nodes=100, time_budget=None, seed=None, min_spacing=None,
                      gamma=None, epsilon=None, rewire=None, connect_candidates=None,
                      rewire_lateness=None, threads=None, snapshots=None, progress=None)
    same_document(json.loads(r.to_json()), cli.json("plan", "--nodes", 100))


def test_none_keywords_take_run_defaults(cli, same_document):
    r = sentinel.run(None, plan=None, nodes=None, seed=None, replan_hz=None,
                     replan_budget=None, replan_nodes=None, noise=None, heading_noise=None,
                     latency=None, dropout=None, control_rate=None, evader_policies=None,
                     trials=None, threads=None)
    same_document(json.loads(r.to_json()), cli.json("run"), keep_top_seconds=True)


def test_none_keywords_take_simulate_defaults(cli, tmp_path):
    wp = tmp_path / "wp.json"
    wp.write_text("[[2,3],[1,2]]")
    r = sentinel.simulate(None, [[2, 3], [1, 2]], order=None, evader_policies=None, seed=None)
    assert r.to_json() == cli.json_text("simulate", "--waypoints", wp)[:-1]


def test_none_keywords_take_map_defaults(cli, same_document):
    # docs/python.md: "an argument left at None takes the command's default" (vary pursuer,
    # method value; grid 41 is the CLI's default)
    doc = cli.json("map", "--grid", 3)
    r = sentinel.map(None, vary=None, grid=3, method=None, nodes=None, time_budget=None,
                     seed=None, threads=None)
    same_document(json.loads(r.to_json()), doc)


def test_none_grid_takes_map_default(cli, same_document):
    doc = cli.json("map")  # 41 x 41, the value method: quick
    r = sentinel.map(grid=None)
    same_document(json.loads(r.to_json()), doc)


def test_none_init_takes_optimize_default(cli):
    # the default init is "plan"; with a small plan this is quick
    r = sentinel.optimize(init=None, nodes=30, intervals=4, max_refinements=0)
    assert r["optimization"]["settings"]["init"] == "plan"


# ------------------------------------------------------------------------ odd argument types

def test_huge_numbers_are_input_errors_not_other_exceptions():
    # beyond any double: must be refused as bad input (InputError), naming the argument
    cases = [
        ("waypoints", lambda: sentinel.simulate(None, [[10 ** 400, 1]])),
        ("evaders", lambda: sentinel.Scenario(**{**BASE, "evaders": [(0.5, 10 ** 400)]})),
        ("scenario", lambda: sentinel.Scenario({**sentinel.Scenario().to_dict(),
                                                "arena": {"width": 10 ** 400, "height": 5}})),
        ("gamma", lambda: sentinel.plan(nodes=10, gamma=10 ** 400)),
        ("nodes", lambda: sentinel.plan(nodes=10 ** 30)),
    ]
    problems = []
    for name, call in cases:
        try:
            call()
            problems.append(f"{name}: accepted")
        except sentinel.InputError:
            pass
        except Exception as e:  # noqa: BLE001 - this is what the test looks for
            problems.append(f"{name}: {type(e).__name__}: {str(e)[:80]}")
    assert not problems, problems


def test_huge_noise_is_not_a_numerical_error():
    # docs/python.md: a NumericalError is a bug (a NaN the library caught). A noise of 1e308 m
    # must be refused as input or flown, never produce a NaN.
    for kwargs in ({"noise": 1e308}, {"heading_noise": 1e308}):
        try:
            sentinel.run(nodes=30, **kwargs)
        except sentinel.InputError:
            pass
        except sentinel.NumericalError as e:
            pytest.fail(f"run({kwargs}) raised NumericalError: {e}")


def test_k_conflict_names_the_value_as_given():
    e = _raise(lambda: sentinel.Scenario().replace(k=2, pursuer_speed=3))
    assert e.field == "k"
    assert e.value == "2"


def test_k_without_evader_speed_is_an_input_error():
    with pytest.raises(sentinel.InputError):
        sentinel.Scenario(k=2, width=5, height=5, pursuer=(3.5, 2.5), evaders=[(0.5, 1)])


def test_garbage_results_raise_input_error_when_read():
    # A document that from_json accepts must not make its attributes raise anything but
    # InputError (docs/python.md "Errors": bad input raises InputError).
    docs = [
        {"format": "sentinel/1", "kind": "value", "value": 3},
        {"format": "sentinel/1", "kind": "value", "value": {"escapes": "x"}},
        {"format": "sentinel/1", "kind": "value", "captures": [{"evader": 0}]},
        {"format": "sentinel/1", "kind": "value",
         "escape_events": [{"evader": 0, "time": 1, "point": [1, 1], "reason": None}]},
        {"format": "sentinel/1", "kind": "map"},
        {"format": "sentinel/1", "kind": "map", "map": {"columns": 3, "rows": 2, "cells": []}},
    ]
    problems = []
    for d in docs:
        try:
            r = sentinel.Result.from_json(d)
        except sentinel.InputError:
            continue
        for attr in ("value", "captures", "escapes", "grid", "order", "scenario", "waypoints",
                     "trajectory"):
            try:
                getattr(r, attr)
            except sentinel.InputError:
                pass
            except Exception as e:  # noqa: BLE001
                problems.append(f"{json.dumps(d)[:70]} .{attr}: {type(e).__name__}")
    assert not problems, problems


def test_draw_raises_a_proper_input_error():
    pytest.importorskip("matplotlib")
    import matplotlib
    matplotlib.use("Agg")
    e = _raise(lambda: sentinel.draw(sentinel.map(grid=3)))
    assert e.field == "result"


def test_scenario_keyword_and_source_together_is_refused():
    with pytest.raises((TypeError, sentinel.InputError)):
        sentinel.Scenario(SCENARIOS / "slow-pursuer.yaml", width=5)


def test_invalid_utf8_is_an_input_error(tmp_path):
    # a file or bytes that are not UTF-8 are bad input like any other
    bad_scenario = tmp_path / "latin1.yaml"
    bad_scenario.write_bytes(b"arena: {width: 5\xff, height: 5}\n")
    bad_result = tmp_path / "latin1.json"
    bad_result.write_bytes(b'{"format":"sentinel/1","kind":"value","x":"\xff"}')
    problems = []
    for name, call in (("Scenario(file)", lambda: sentinel.Scenario(bad_scenario)),
                       ("Result.load", lambda: sentinel.Result.load(bad_result)),
                       ("Result.from_json(bytes)", lambda: sentinel.Result.from_json(b"\xff\xfe"))):
        try:
            call()
            problems.append(f"{name}: accepted")
        except sentinel.InputError:
            pass
        except Exception as e:  # noqa: BLE001
            problems.append(f"{name}: {type(e).__name__}: {str(e)[:60]}")
    assert not problems, problems


def test_nan_in_a_scenario_dict_names_its_field(tmp_path):
    # the same scenario as a file names arena.width; a dict is read "by the library's own
    # reader, the one that reads files" (docs/python.md), so its error names the field too
    path = tmp_path / "nan.yaml"
    path.write_text("arena: {width: .nan, height: 5}\n"
                    "pursuer: {position: [3.5, 2.5], speed: 1.5}\n"
                    "evaders: {speed: 1.0, positions: [[0.0, 4.0]]}\n")
    from_file = _raise(lambda: sentinel.Scenario(path))
    assert from_file.field == "arena.width"
    d = {"arena": {"width": math.nan, "height": 5},
         "pursuer": {"position": [3.5, 2.5], "speed": 1.5},
         "evaders": {"speed": 1.0, "positions": [[0.0, 4.0]]}}
    from_dict = _raise(lambda: sentinel.Scenario(d))
    assert from_dict.field == "arena.width"
    # keywords name the keyword
    kw = _raise(lambda: sentinel.Scenario(**{**BASE, "width": math.nan}))
    assert kw.field == "width" and kw.value == "nan"


# ----------------------------------------------- issue 27: the CLI's words, the keyword named

# (keyword, the schema field it sets, the value a scenario file gives it)
NAN_FIELDS = [("width", "arena.width"), ("safe_radius", "safe_house.radius"),
              ("pursuer_speed", "pursuer.speed"), ("capture_radius", "pursuer.capture_radius"),
              ("evader_speed", "evaders.speed"), ("time_step", "simulation.time_step")]


def _file_with(tmp_path, field, value):
    """The BASE scenario as a YAML file, `field` (a schema path) set to the text `value`."""
    d = sentinel.Scenario(**BASE).to_dict()
    section, key = field.split(".")
    d.setdefault(section, {})[key] = "@"
    path = tmp_path / f"{field}.yaml"
    path.write_text(json.dumps(d).replace('"@"', value))
    return path


@pytest.mark.parametrize("keyword,field", NAN_FIELDS, ids=[f[0] for f in NAN_FIELDS])
def test_nan_keyword_gets_the_clis_message(cli, tmp_path, keyword, field):
    # `sentinel value` of a file with .nan there says "FIELD = nan: must be a finite number";
    # the keyword gets that message with its own name in place of the field.
    expected = cli.error("value", _file_with(tmp_path, field, ".nan")).replace(field, keyword)
    for call in (lambda: sentinel.Scenario(**{**BASE, keyword: math.nan}),
                 lambda: sentinel.Scenario(**BASE).replace(**{keyword: float("nan")}),
                 lambda: sentinel.Scenario(**{**BASE, keyword: np.float64("nan")})):
        e = _raise(call)
        assert (e.field, e.value) == (keyword, "nan")
        assert str(e) == expected


def test_infinite_keyword_gets_the_clis_message(cli, tmp_path):
    expected = cli.error("value", _file_with(tmp_path, "pursuer.speed", ".inf"))
    e = _raise(lambda: sentinel.Scenario(**{**BASE, "pursuer_speed": math.inf}))
    assert str(e) == expected.replace("pursuer.speed", "pursuer_speed")


def test_nan_in_a_point_keyword_names_the_coordinate(cli, tmp_path):
    d = sentinel.Scenario(**BASE).to_dict()
    path = tmp_path / "nan-evader.yaml"
    path.write_text(json.dumps(d).replace("[0.5, 4.0]", "[0.5, .nan]"))
    expected = cli.error("value", path)  # evaders.positions[1][1] = nan: ...
    e = _raise(lambda: sentinel.Scenario(**{**BASE, "evaders": np.array([[0.5, 1], [0.5,
                                                                                   np.nan]])}))
    assert str(e) == expected.replace("evaders.positions", "evaders")


def test_nan_in_a_scenario_dict_is_the_clis_message(cli, tmp_path):
    expected = cli.error("value", _file_with(tmp_path, "pursuer.speed", ".nan"))
    d = sentinel.Scenario(**BASE).to_dict()
    d["pursuer"]["speed"] = math.nan
    for call in (lambda: sentinel.Scenario(d), lambda: sentinel.plan(d, nodes=10)):
        assert str(_raise(call)) == expected


@pytest.mark.parametrize("points", [[[1.0, math.nan]], np.array([[1.0, np.nan]]),
                                    [(1, 1), (2, math.inf)]], ids=["list", "array", "inf"])
def test_nan_in_waypoints_names_the_coordinate(points):
    # as the scenario reader words a non-finite number: FIELD = nan: must be a finite number
    e = _raise(lambda: sentinel.simulate(None, points))
    bad = len(points) - 1
    assert e.field == f"waypoints[{bad}][1]"
    assert e.value in ("nan", "inf")
    assert e.rule == "must be a finite number"


def test_nan_in_a_plan_or_result_names_the_member():
    e = _raise(lambda: sentinel.run(plan=[[1, 1], [math.nan, 2]]))
    assert (e.field, e.value, e.rule) == ("plan[1][0]", "nan", "must be a finite number")
    d = sentinel.value().to_dict()
    d["value"]["distance"] = math.nan
    e = _raise(lambda: sentinel.Result.from_json(d))
    assert (e.field, e.value) == ("result.value.distance", "nan")


def _writers(result):
    """Every method that writes a file, with the CLI command and flag that write the same."""
    return [(result.save, ".json", ["value", "--json", "--out"]),
            (result.html, ".html", ["plan", "--nodes", "10", "--html"]),
            (result.figure, ".png", ["plan", "--nodes", "10", "--figure"])]


@pytest.mark.parametrize("directory", ["/no/such/dir", "/dev/null"])
def test_writing_into_a_missing_directory_is_the_clis_message(cli, directory):
    for write, extension, command in _writers(sentinel.value()):
        target = f"{directory}/x{extension}"
        # "--out = /no/such/dir/x.json: cannot be written: directory /no/such/dir does not
        # exist", the path argument named in place of the flag
        expected = cli.error(*command, target).replace(command[-1], "path")
        e = _raise(lambda: write(target))
        assert (e.field, e.value) == ("path", target), command
        assert str(e) == expected, command


def test_a_figure_into_a_missing_directory_is_plots_message(cli, tmp_path):
    result_file = tmp_path / "v.json"
    sentinel.value().save(result_file)
    expected = cli.error("plot", result_file, "--out", "/no/such/dir/x.png")
    expected = expected.replace("--out", "path")
    e = _raise(lambda: sentinel.value().figure("/no/such/dir/x.png"))
    assert str(e) == expected


def test_writing_onto_a_directory_is_the_clis_message(cli, tmp_path):
    expected = cli.error("value", "--json", "--out", tmp_path).replace("--out", "path")
    e = _raise(lambda: sentinel.value().save(tmp_path))
    assert str(e) == expected


# Every callable and the keywords it takes: an unknown one is named, and these listed.
KEYWORDS = [
    ("value", lambda **kw: sentinel.value(**kw), ["scenario"]),
    ("simulate", lambda **kw: sentinel.simulate(**kw),
     ["scenario", "waypoints", "order", "evader_policies", "seed", "scenario_override"]),
    ("plan", lambda **kw: sentinel.plan(**kw),
     ["scenario", "nodes", "time_budget", "seed", "min_spacing", "gamma", "epsilon", "rewire",
      "connect_candidates", "rewire_lateness", "threads", "tree", "snapshots", "progress"]),
    ("optimize", lambda **kw: sentinel.optimize(**kw),
     ["scenario", "init", "nodes", "seed", "sharpness", "intervals", "mesh_tolerance",
      "max_refinements", "max_iterations", "time_budget"]),
    ("run", lambda **kw: sentinel.run(**kw),
     ["scenario", "plan", "nodes", "seed", "replan_hz", "replan_budget", "replan_nodes",
      "replan_background", "noise", "heading_noise", "latency", "dropout", "control_rate",
      "evader_policies", "trials", "threads"]),
    ("map", lambda **kw: sentinel.map(**kw),
     ["scenario", "vary", "grid", "method", "nodes", "time_budget", "seed", "threads"]),
    ("Scenario", lambda **kw: sentinel.Scenario(**kw),
     ["width", "height", "safe_center", "safe_radius", "pursuer", "pursuer_speed",
      "capture_radius", "evaders", "evader_speed", "evader_speeds", "time_step", "time_limit"]),
    ("replace", lambda **kw: sentinel.Scenario().replace(**kw),
     ["width", "pursuer_speed", "time_limit", "k"]),
    ("figure", lambda **kw: sentinel.value().figure("/tmp/not-written.png", **kw),
     ["path", "kind", "width", "height", "compare", "label", "compare_label"]),
]


@pytest.mark.parametrize("name,call,allowed", KEYWORDS, ids=[k[0] for k in KEYWORDS])
def test_unknown_keyword_is_named_with_the_allowed_ones(name, call, allowed):
    with pytest.raises(sentinel.KeywordError) as info:
        call(nodez=5)
    e = info.value
    assert isinstance(e, sentinel.InputError)
    assert isinstance(e, TypeError)  # what Python raises for an unknown keyword, too
    assert (e.field, e.value) == ("keyword", "nodez")
    assert f"{name}()" in e.rule
    for keyword in allowed:
        assert keyword in e.rule, keyword
    assert str(e) == f"keyword = nodez: {e.rule}"
    assert "incompatible" not in str(e) and "Invoked with" not in str(e)


def test_a_keyword_given_twice_or_too_many_positionals_are_type_errors():
    for call, words in ((lambda: sentinel.plan(None, scenario=None), "scenario"),
                        (lambda: sentinel.plan(None, 100), "positional"),
                        (lambda: sentinel.simulate(None, [[1, 1]], 3), "positional")):
        with pytest.raises(TypeError) as info:
            call()
        assert words in str(info.value)
        assert "Invoked with" not in str(info.value)


def test_signatures_are_introspectable():
    import inspect
    for function, parameters in ((sentinel.plan, KEYWORDS[2][2]), (sentinel.run, KEYWORDS[4][2]),
                                 (sentinel.value, ["scenario"])):
        signature = inspect.signature(function)
        assert list(signature.parameters) == parameters
        assert all(p.default is None or p.default in (False, "plan", "pursuer", 41, "value")
                   for p in signature.parameters.values())


def test_a_plan_of_many_evaders_takes_the_clis_default_limits():
    # No nodes= or time_budget=: 1000 nodes up to 7 evaders, 300 (or 20 s) beyond, as
    # `sentinel plan` does; a snapshot beyond the limit is refused before any work.
    def edge(n):
        return dict(BASE, evaders=[(0.0, 0.3 + 4.4 * i / (n - 1)) for i in range(n)])
    e = _raise(lambda: sentinel.plan(sentinel.Scenario(**edge(8)), snapshots=[301]))
    assert (e.field, e.value) == ("snapshots", "301") and "nodes=300" in e.rule
    e = _raise(lambda: sentinel.plan(sentinel.Scenario(**edge(7)), snapshots=[1001]))
    assert "nodes=1000" in e.rule


def test_more_threads_than_cores_is_one_warning_of_ours():
    import os
    import warnings
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        sentinel.plan(nodes=30, threads=999)
    cores = os.cpu_count()
    messages = [str(w.message) for w in caught]
    assert any(m.startswith(f"threads=999 is more than this machine's {cores}") for m in messages)
