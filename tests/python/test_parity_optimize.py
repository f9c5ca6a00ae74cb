"""optimize() gives the CLI's optimization for the same scenario and settings: value, order,
legs, waypoints and the rest of the document, wall-clock seconds excepted. Small settings: a
collocation run takes seconds."""

import json

import pytest

from conftest import SCENARIOS, sentinel


@pytest.fixture(scope="module")
def polished(cli):
    args = ["--nodes", 60, "--seed", 3, "--intervals", 6, "--max-refinements", 2]
    text = cli.json_text("optimize", *args)
    r = sentinel.optimize(nodes=60, seed=3, intervals=6, max_refinements=2)
    return r, json.loads(text), text


def test_optimize_from_plan_value_order_legs(polished):
    r, doc, _ = polished
    assert r.kind == "optimization"
    assert r.value.escapes == doc["value"]["escapes"]
    assert r.value.distance == doc["value"]["distance"]
    assert r.order == doc["order"]
    assert r["legs"] == doc["legs"]
    assert r.waypoints.tolist() == doc["waypoints"]
    assert r.method == doc["method"]


def test_optimize_from_plan_whole_document(polished, same_document):
    r, doc, _ = polished
    same_document(json.loads(r.to_json()), doc)
    assert r["optimization"]["settings"] == doc["optimization"]["settings"]
    assert r["optimization"]["settings"]["planner_nodes"] == 60
    assert r["optimization"]["settings"]["planner_seed"] == 3


def test_optimize_straight_matches_cli(cli, same_document):
    path = SCENARIOS / "slow-pursuer.yaml"
    args = [path, "--init", "straight", "--intervals", 4, "--max-refinements", 1,
            "--sharpness", 300, "--mesh-tolerance", 1e-6, "--max-iterations", 500]
    doc = cli.json("optimize", *args)
    r = sentinel.optimize(path, init="straight", intervals=4, max_refinements=1, sharpness=300,
                          mesh_tolerance=1e-6, max_iterations=500)
    assert (r.value.escapes, r.value.distance) == (doc["value"]["escapes"],
                                                  doc["value"]["distance"])
    assert r.order == doc["order"]
    assert r["legs"] == doc["legs"]
    same_document(json.loads(r.to_json()), doc)
    s = r["optimization"]["settings"]
    assert s["init"] == "straight" and s["planner_nodes"] is None
    assert s["sharpness"] == 300 and s["intervals"] == 4


def test_optimize_settings_change_the_result(polished):
    # guards the parity tests: a different plan seed is a different document
    r, doc, _ = polished
    other = sentinel.optimize(nodes=60, seed=4, intervals=6, max_refinements=2)
    assert other["optimization"]["settings"]["planner_seed"] == 4
    assert other["optimization"]["plan"]["waypoints"] != doc["optimization"]["plan"]["waypoints"]
