"""plan() gives the CLI's plan for the same scenario, settings and seed: everything but the
wall-clock fields (stats.seconds, progress[*].seconds, snapshots' stats.seconds)."""

import json
import math

import pytest

from conftest import SCENARIOS, mask_seconds_text, sentinel


def _check(cli, same_document, cli_args, **kwargs):
    text = cli.json_text("plan", *cli_args)
    r = sentinel.plan(kwargs.pop("scenario", None), **kwargs)
    same_document(json.loads(r.to_json()), json.loads(text))
    # and the text itself, with only the timing numbers masked
    assert mask_seconds_text(r.to_json()) == mask_seconds_text(text[:-1])
    return r, json.loads(text)


def test_plan_builtin_nodes_seed(cli, same_document):
    r, doc = _check(cli, same_document, ["--nodes", 200, "--seed", 3], nodes=200, seed=3)
    assert r.kind == "plan" and r.method == "tree"
    assert r["stats"]["nodes"] == 200
    assert r["settings"]["seed"] == 3 and r["settings"]["max_nodes"] == 200
    assert r.value.distance == doc["value"]["distance"]
    assert r.waypoints.tolist() == doc["waypoints"]


def test_plan_seed_matters(cli):
    # guards the parity tests: another seed gives another plan
    a = sentinel.plan(nodes=200, seed=3)
    b = sentinel.plan(nodes=200, seed=4)
    assert a.to_json() != b.to_json()
    assert a.waypoints.tolist() != b.waypoints.tolist()


def test_plan_default_seed_is_clis(cli, same_document):
    _check(cli, same_document, ["--nodes", 150], nodes=150)


@pytest.mark.parametrize("name", ["thesis-fig6.10.yaml", "thesis-fig5.3a.yaml",
                                  "large-radius.yaml", "slow-pursuer.yaml"])
def test_plan_scenario_files(cli, same_document, name):
    path = SCENARIOS / name
    _check(cli, same_document, [path, "--nodes", 150, "--seed", 5],
           scenario=path, nodes=150, seed=5)


def test_plan_every_setting(cli, same_document):
    path = SCENARIOS / "thesis-fig6.12.yaml"
    r, doc = _check(
        cli, same_document,
        [path, "--nodes", 180, "--seed", 11, "--min-spacing", 0.05, "--gamma", 2.5,
         "--epsilon", 0.5, "--rewire", "node", "--connect-candidates", 4,
         "--rewire-lateness", 1.5, "--threads", 1],
        scenario=path, nodes=180, seed=11, min_spacing=0.05, gamma=2.5, epsilon=0.5,
        rewire="node", connect_candidates=4, rewire_lateness=1.5, threads=1)
    s = r["settings"]
    assert (s["min_spacing"], s["gamma"], s["choose_type_epsilon"], s["rewire_rule"],
            s["connect_candidates"], s["rewire_lateness"], s["threads"]) == \
        (0.05, 2.5, 0.5, "node", 4, 1.5, 1)


def test_plan_rewire_lateness_infinite(cli, same_document):
    r, doc = _check(cli, same_document, ["--nodes", 150, "--rewire-lateness", "inf"],
                    nodes=150, rewire_lateness=math.inf)
    assert doc["settings"]["rewire_lateness"] is None
    assert r["settings"]["rewire_lateness"] is None


def test_plan_threads_do_not_change_the_plan(cli, same_document):
    text = cli.json_text("plan", "--nodes", 200, "--seed", 2, "--threads", 1)
    for threads in (0, 2):
        r = sentinel.plan(nodes=200, seed=2, threads=threads)
        doc = json.loads(r.to_json())
        assert doc["settings"]["threads"] == threads
        doc["settings"]["threads"] = 1
        same_document(doc, json.loads(text))


def test_plan_tree_and_snapshots(cli, same_document):
    path = SCENARIOS / "thesis-fig6.10.yaml"
    r, doc = _check(cli, same_document,
                    [path, "--nodes", 160, "--seed", 2, "--tree", "--snapshots", "40,100,160"],
                    scenario=path, nodes=160, seed=2, tree=True, snapshots=[40, 100, 160])
    assert len(r["snapshots"]) == 3
    assert len(r["tree"]["nodes"]) == 160
    assert [s["stats"]["nodes"] for s in r["snapshots"]] == [40, 100, 160]


def test_plan_tree_only(cli, same_document):
    r, doc = _check(cli, same_document, ["--nodes", 120, "--tree"], nodes=120, tree=True)
    assert "tree" in r.keys() and "snapshots" not in r.keys()


def test_plan_without_tree_has_no_tree(cli):
    r = sentinel.plan(nodes=120)
    assert "tree" not in r.keys()


def test_plan_of_a_timed_run_is_reproduced_by_its_node_count(cli, same_document):
    # docs/json.md "Reproducing a plan": a timed run's stats.nodes and seed reproduce it
    timed = sentinel.plan(time_budget=0.2, seed=9)
    n = timed["stats"]["nodes"]
    assert timed["settings"]["max_nodes"] == 0
    assert timed["settings"]["time_budget"] == 0.2
    if timed["stats"]["cut_short"]:
        pytest.skip("the deadline cut the last iteration short on this machine")
    text = cli.json_text("plan", "--nodes", n, "--seed", 9)
    again = json.loads(text)
    assert timed.value.escapes == again["value"]["escapes"]
    assert timed.value.distance == again["value"]["distance"]
    assert timed.waypoints.tolist() == again["waypoints"]


def test_plan_with_both_limits_matches_cli_settings(cli):
    r = sentinel.plan(nodes=100, time_budget=30)
    doc = cli.json("plan", "--nodes", 100, "--time-budget", 30)
    assert r["settings"] == doc["settings"]
    assert r["stats"]["nodes"] == doc["stats"]["nodes"] == 100
    assert r["stats"]["termination"] == doc["stats"]["termination"]
