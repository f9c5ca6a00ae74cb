"""value() and simulate() give the CLI's numbers, byte for byte (neither has a timing field)."""

import json

import numpy as np
import pytest

from conftest import SCENARIOS, sentinel

SCENARIO_FILES = sorted(p.name for p in SCENARIOS.glob("*.yaml"))


def test_value_builtin_matches_cli_byte_for_byte(cli):
    text = cli.json_text("value")
    r = sentinel.value()
    assert r.kind == "value"
    assert r.to_json() == text[:-1]
    assert text.endswith("\n") and not text[:-1].endswith("\n")
    # None is the built-in scenario, and so is an explicit Scenario().
    assert sentinel.value(None).to_json() == text[:-1]
    assert sentinel.value(sentinel.Scenario()).to_json() == text[:-1]


@pytest.mark.parametrize("name", SCENARIO_FILES)
def test_value_of_every_documented_scenario_matches_cli(cli, name):
    path = SCENARIOS / name
    text = cli.json_text("value", path)[:-1]
    # every form of the scenario argument: a str, a Path, a Scenario, a dict
    assert sentinel.value(str(path)).to_json() == text
    assert sentinel.value(path).to_json() == text
    assert sentinel.value(sentinel.Scenario(path)).to_json() == text
    assert sentinel.value(sentinel.Scenario(path).to_dict()).to_json() == text


def test_value_attributes_agree_with_cli_json(cli):
    doc = cli.json("value", SCENARIOS / "thesis-fig6.10.yaml")
    r = sentinel.value(SCENARIOS / "thesis-fig6.10.yaml")
    assert r.value.escapes == doc["value"]["escapes"]
    assert r.value.distance == doc["value"]["distance"]
    assert r.order == doc["order"]
    assert r.exact == doc["exact"]
    assert r.warnings == doc["warnings"]
    assert len(r.captures) == len(doc["captures"])
    for c, d in zip(r.captures, doc["captures"]):
        assert isinstance(c, sentinel.Capture)
        assert (c.evader, c.time, tuple(c.point), c.distance, c.knife_edge) == \
            (d["evader"], d["time"], tuple(d["point"]), d["distance"], d["knife_edge"])


def test_value_with_an_escape_matches_cli(cli, tmp_path):
    # slow pursuer and an evader near the safe house: someone escapes
    scenario = sentinel.Scenario(width=5, height=5, pursuer=(0.5, 0.5), pursuer_speed=1.05,
                                 evaders=[(0.2, 4.8), (2.5, 4.5)], evader_speed=1.0)
    path = tmp_path / "escape.json"
    path.write_text(scenario.to_json())
    text = cli.json_text("value", path)[:-1]
    r = sentinel.value(scenario)
    assert r.to_json() == text
    doc = json.loads(text)
    assert doc["value"]["escapes"] >= 1
    assert r.value.escapes == doc["value"]["escapes"]
    assert len(r.escapes) == len(doc["escape_events"])
    for e, d in zip(r.escapes, doc["escape_events"]):
        assert isinstance(e, sentinel.Escape)
        assert (e.evader, e.time, tuple(e.point), e.reason) == \
            (d["evader"], d["time"], tuple(d["point"]), d["reason"])


# ---------------------------------------------------------------------------------- simulate

POINTS = [[2.0, 3.0], [1.0, 2.0], [1.5, 1.0]]


def test_simulate_points_matches_cli(cli, tmp_path):
    wp = tmp_path / "wp.json"
    wp.write_text(json.dumps(POINTS))
    text = cli.json_text("simulate", "--waypoints", wp)[:-1]
    assert sentinel.simulate(None, POINTS).to_json() == text
    assert sentinel.simulate(None, waypoints=POINTS).to_json() == text
    # a list of tuples and a (k, 2) array are the same points
    assert sentinel.simulate(None, [tuple(p) for p in POINTS]).to_json() == text
    assert sentinel.simulate(None, np.array(POINTS)).to_json() == text


def test_simulate_points_with_order_matches_cli(cli, tmp_path):
    wp = tmp_path / "wp.json"
    wp.write_text(json.dumps(POINTS))
    for order in ([0, 1], [1, 0]):
        text = cli.json_text("simulate", "--waypoints", wp, "--order",
                             ",".join(map(str, order)))[:-1]
        r = sentinel.simulate(None, POINTS, order=order)
        assert r.to_json() == text
        assert r.order == order
    # the two orders really give different games (else the check above proves little)
    assert sentinel.simulate(None, POINTS, order=[0, 1]).to_json() != \
        sentinel.simulate(None, POINTS, order=[1, 0]).to_json()


def test_simulate_on_a_scenario_file_matches_cli(cli, tmp_path):
    path = SCENARIOS / "thesis-fig6.10.yaml"
    pts = [[3.0, 2.0], [2.0, 2.5]]
    wp = tmp_path / "wp.json"
    wp.write_text(json.dumps(pts))
    text = cli.json_text("simulate", path, "--waypoints", wp, "--order", "2,1,0")[:-1]
    assert sentinel.simulate(path, pts, order=(2, 1, 0)).to_json() == text


def test_simulate_replays_a_plan_result_like_cli(cli, tmp_path):
    plan_file = tmp_path / "plan.json"
    cli.run("plan", SCENARIOS / "thesis-fig6.10.yaml", "--nodes", 150, "--seed", 4, "--json",
            "--out", plan_file)
    text = cli.json_text("simulate", "--waypoints", plan_file)[:-1]
    # the CLI's file read back, and the module's own plan of the same scenario and seed
    from_cli = sentinel.Result.load(plan_file)
    assert sentinel.simulate(None, from_cli).to_json() == text
    own = sentinel.plan(SCENARIOS / "thesis-fig6.10.yaml", nodes=150, seed=4)
    assert sentinel.simulate(None, own).to_json() == text
    # a Result's dict is a result too
    assert sentinel.simulate(None, own.to_dict()).to_json() == text
    # giving the same scenario explicitly is allowed and changes nothing
    assert sentinel.simulate(SCENARIOS / "thesis-fig6.10.yaml", own).to_json() == text
    # the replay reaches the plan's value (docs/json.md)
    assert sentinel.simulate(None, own).value == own.value


def test_simulate_replays_an_optimization_with_legs_like_cli(cli, tmp_path):
    out = tmp_path / "opt.json"
    cli.run("optimize", "--nodes", 40, "--intervals", 6, "--max-refinements", 1, "--json",
            "--out", out)
    text = cli.json_text("simulate", "--waypoints", out)[:-1]
    assert sentinel.simulate(None, sentinel.Result.load(out)).to_json() == text
    assert "legs" in json.loads(text)


def test_simulate_scenario_override_matches_cli(cli, tmp_path):
    plan_file = tmp_path / "plan.json"
    cli.run("plan", "--nodes", 100, "--json", "--out", plan_file)
    other = SCENARIOS / "slow-pursuer.yaml"
    text = cli.json_text("simulate", other, "--waypoints", plan_file, "--scenario-override")[:-1]
    r = sentinel.simulate(other, sentinel.Result.load(plan_file), scenario_override=True)
    assert r.to_json() == text
    # without the override, a different scenario is refused, as the CLI refuses it
    cli.error("simulate", other, "--waypoints", plan_file)
    with pytest.raises(sentinel.InputError):
        sentinel.simulate(other, sentinel.Result.load(plan_file))


@pytest.mark.parametrize("seed", [1, 7])
def test_simulate_evader_policies_with_seed_match_cli(cli, tmp_path, seed):
    plan_file = tmp_path / "plan.json"
    cli.run("plan", "--nodes", 120, "--seed", 2, "--json", "--out", plan_file)
    text = cli.json_text("simulate", "--waypoints", plan_file, "--evader-policy", "0=noisy:0.3",
                         "--evader-policy", "1=straight", "--seed", seed)[:-1]
    plan = sentinel.Result.load(plan_file)
    as_list = sentinel.simulate(None, plan, evader_policies=["0=noisy:0.3", "1=straight"],
                                seed=seed)
    assert as_list.to_json() == text
    as_dict = sentinel.simulate(None, plan, evader_policies={0: "noisy:0.3", 1: "straight"},
                                seed=seed)
    assert as_dict.to_json() == text
    assert as_list["evader_policies"] == json.loads(text)["evader_policies"]


def test_simulate_noisy_seed_matters():
    # guards the test above: the seed does change a noisy evader's game
    plan = sentinel.plan(nodes=120, seed=2)
    a = sentinel.simulate(None, plan, evader_policies=["0=noisy:0.3"], seed=1)
    b = sentinel.simulate(None, plan, evader_policies=["0=noisy:0.3"], seed=7)
    assert a.to_json() != b.to_json()


def test_simulate_scripted_policy_matches_cli(cli, tmp_path):
    wp = tmp_path / "wp.json"
    wp.write_text(json.dumps(POINTS))
    text = cli.json_text("simulate", "--waypoints", wp, "--evader-policy",
                         "1=scripted:1,0.5;2.5,0.5")[:-1]
    r = sentinel.simulate(None, POINTS, evader_policies=["1=scripted:1,0.5;2.5,0.5"])
    assert r.to_json() == text


def test_simulate_a_result_with_another_order_like_cli(cli, tmp_path):
    plan_file = tmp_path / "plan.json"
    cli.run("plan", "--nodes", 100, "--seed", 3, "--json", "--out", plan_file)
    plan = sentinel.Result.load(plan_file)
    own = cli.json_text("simulate", "--waypoints", plan_file)[:-1]
    other = [1, 0] if plan.order == [0, 1] else [0, 1]
    text = cli.json_text("simulate", "--waypoints", plan_file, "--order",
                         ",".join(map(str, other)))[:-1]
    assert sentinel.simulate(None, plan).to_json() == own
    r = sentinel.simulate(None, plan, order=other)
    assert r.to_json() == text
    assert r.order == other and r.exact is None


def test_simulate_on_another_scenario_with_its_order(cli, tmp_path):
    plan_file = tmp_path / "plan.json"
    cli.run("plan", "--nodes", 100, "--json", "--out", plan_file)
    other = SCENARIOS / "thesis-fig6.10.yaml"   # three evaders: the plan's order no longer fits
    msg = cli.error("simulate", other, "--waypoints", plan_file, "--scenario-override")
    with pytest.raises(sentinel.InputError) as e:
        sentinel.simulate(other, sentinel.Result.load(plan_file), scenario_override=True)
    assert str(e.value) == msg.replace("--waypoints", "waypoints")
    text = cli.json_text("simulate", other, "--waypoints", plan_file, "--scenario-override",
                         "--order", "2,1,0")[:-1]
    assert sentinel.simulate(other, sentinel.Result.load(plan_file), scenario_override=True,
                             order=[2, 1, 0]).to_json() == text
