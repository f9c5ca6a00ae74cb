"""run() flies what `sentinel run` flies, with the same numbers: the built-in robot case, a plan
given as a Result, trials, replanning (with a node limit reached well inside the budget, so that
no replan is cut short and the run is reproducible: docs/closed-loop.md), evader policies, and a
scenario's closed_loop section with keywords over it. Wall-clock fields (replans[*].seconds)
are left out; the top-level "seconds" is game time and is compared."""

import json

import pytest

from conftest import SCENARIOS, sentinel


def _same(cli, same_document, cli_args, scenario=None, **kwargs):
    doc = cli.json("run", *cli_args)
    r = sentinel.run(scenario, **kwargs)
    assert r.kind == "run"
    same_document(json.loads(r.to_json()), doc, keep_top_seconds=True)
    return r, doc


def _not_cut_short(doc):
    assert all(not rp["cut_short"] for rp in doc.get("replans", [])), \
        "a replan was cut short by its budget: the run is machine-dependent"


def test_run_builtin_robot_case(cli, same_document):
    r, doc = _same(cli, same_document, [])
    assert r.scenario == sentinel.Scenario.robot()
    assert r.value.escapes == doc["value"]["escapes"]
    assert r.value.distance == doc["value"]["distance"]
    assert r["planned"]["value"] == doc["planned"]["value"]
    assert r["seconds"] == doc["seconds"]


def test_run_seed_and_nodes(cli, same_document):
    _same(cli, same_document, ["--seed", 4, "--nodes", 120], seed=4, nodes=120)


def test_run_seed_matters():
    a = sentinel.run(seed=4, nodes=120)
    b = sentinel.run(seed=5, nodes=120)
    assert a["series"] != b["series"]


def test_run_scenario_file_with_noise_settings(cli, same_document):
    path = SCENARIOS / "thesis-fig6.12.yaml"
    _same(cli, same_document,
          [path, "--noise", 0.002, "--heading-noise", 0.01, "--latency", 0.02, "--dropout", 0.1,
           "--control-rate", 40, "--seed", 2],
          scenario=path, noise=0.002, heading_noise=0.01, latency=0.02, dropout=0.1,
          control_rate=40, seed=2)


def test_run_trials(cli, same_document):
    path = SCENARIOS / "thesis-fig6.6.yaml"
    r, doc = _same(cli, same_document, [path, "--trials", 4, "--seed", 3, "--threads", 2],
                   scenario=path, trials=4, seed=3, threads=2)
    assert r["trials"]["count"] == 4
    assert r["trials"] == doc["trials"]


def test_run_trials_do_not_depend_on_threads(cli):
    path = SCENARIOS / "thesis-fig6.6.yaml"
    a = sentinel.run(path, trials=3, threads=1)
    b = sentinel.run(path, trials=3, threads=2)
    assert a["trials"] == b["trials"]


def test_run_replanning_reproducible(cli, same_document):
    path = SCENARIOS / "thesis-fig6.4.yaml"
    args = [path, "--replan-hz", 1, "--replan-nodes", 30, "--replan-budget", 1]
    r, doc = _same(cli, same_document, args, scenario=path, replan_hz=1, replan_nodes=30,
                   replan_budget=1)
    _not_cut_short(doc)
    _not_cut_short(json.loads(r.to_json()))
    assert len(r["replans"]) == len(doc["replans"]) > 3
    assert r["closed_loop"]["replan"] == {"rate": 1.0, "budget": 1.0, "nodes": 30, "background": False}


def test_run_evader_policies(cli, same_document):
    path = SCENARIOS / "thesis-fig6.4.yaml"
    args = [path, "--evader-policy", "0=scripted:1,0.5;2.5,0.5", "--evader-policy",
            "1=noisy:0.3:0.5", "--seed", 6]
    _same(cli, same_document, args, scenario=path,
          evader_policies=["0=scripted:1,0.5;2.5,0.5", "1=noisy:0.3:0.5"], seed=6)
    _same(cli, same_document, args, scenario=path,
          evader_policies={0: "scripted:1,0.5;2.5,0.5", 1: "noisy:0.3:0.5"}, seed=6)


def test_run_a_plan_result(cli, same_document, tmp_path):
    path = SCENARIOS / "thesis-fig6.10.yaml"
    plan_file = tmp_path / "plan.json"
    cli.run("plan", path, "--nodes", 150, "--seed", 8, "--json", "--out", plan_file)
    doc = cli.json("run", "--plan", plan_file)
    assert doc["method"] == "file"
    # the CLI's plan read back, and the module's own plan of the same scenario and seed
    for plan in (sentinel.Result.load(plan_file),
                 sentinel.plan(path, nodes=150, seed=8)):
        r = sentinel.run(plan=plan)
        same_document(json.loads(r.to_json()), doc, keep_top_seconds=True)
        assert r.method == "file"
        # with the plan's own scenario given too
        r2 = sentinel.run(path, plan=plan)
        same_document(json.loads(r2.to_json()), doc, keep_top_seconds=True)


def test_run_the_plan_replays_to_planned_value(cli, tmp_path):
    # docs/json.md: `sentinel simulate --waypoints RUN.json` replays the plan to planned.value
    r = sentinel.run(SCENARIOS / "thesis-fig6.8.yaml")
    assert sentinel.simulate(None, r).value == sentinel.Outcome(
        r["planned"]["value"]["escapes"],
        r["planned"]["value"]["distance"] if r["planned"]["value"]["distance"] is not None
        else float("inf"))


# --------------------------------------------------------------------- closed_loop sections

def test_run_flies_the_files_closed_loop_section(cli, same_document, closed_loop_file):
    doc = cli.json("run", closed_loop_file)
    _not_cut_short(doc)
    assert doc["closed_loop"]["control_rate"] == 40
    assert doc["closed_loop"]["evader_policies"] == ["1=straight"]
    for scenario in (sentinel.Scenario(closed_loop_file), str(closed_loop_file),
                     closed_loop_file, sentinel.Scenario.load(closed_loop_file),
                     sentinel.Scenario(closed_loop_file).to_dict(),
                     sentinel.Scenario.from_text(closed_loop_file.read_text())):
        r = sentinel.run(scenario)
        same_document(json.loads(r.to_json()), doc, keep_top_seconds=True)


def test_the_section_makes_a_difference(cli, closed_loop_file):
    # guards the test above: without the section the run is another one
    plain = cli.json("run", SCENARIOS / "thesis-fig6.4.yaml")
    with_section = sentinel.run(sentinel.Scenario(closed_loop_file))
    assert with_section["closed_loop"] != plain["closed_loop"]
    assert with_section["series"] != plain["series"]


def test_run_keywords_override_the_section(cli, same_document, closed_loop_file):
    doc = cli.json("run", closed_loop_file, "--control-rate", 50, "--evader-policy",
                   "0=straight", "--replan-hz", 0.25, "--seed", 3)
    _not_cut_short(doc)
    r = sentinel.run(sentinel.Scenario(closed_loop_file), control_rate=50,
                     evader_policies=["0=straight"], replan_hz=0.25, seed=3)
    same_document(json.loads(r.to_json()), doc, keep_top_seconds=True)
    assert r["closed_loop"]["evader_policies"] == ["0=straight"]
    # the section's other settings are kept
    assert r["closed_loop"]["motion_capture"]["position_noise"] == 0.001
    assert r["closed_loop"]["replan"]["nodes"] == 30


def test_replace_keeps_the_closed_loop_section(closed_loop_file):
    s = sentinel.Scenario(closed_loop_file)
    moved = s.replace(pursuer=(3.9, 2.5))
    assert moved.closed_loop == s.closed_loop
    assert sentinel.run(moved)["closed_loop"]["control_rate"] == 40


def test_run_an_optimization_result(cli, same_document, tmp_path):
    path = SCENARIOS / "thesis-fig6.4.yaml"
    opt = tmp_path / "opt.json"
    cli.run("optimize", path, "--nodes", 40, "--intervals", 5, "--max-refinements", 1, "--json",
            "--out", opt)
    doc = cli.json("run", "--plan", opt)
    r = sentinel.run(plan=sentinel.Result.load(opt))
    same_document(json.loads(r.to_json()), doc, keep_top_seconds=True)


def test_run_a_list_of_points(cli, same_document, tmp_path):
    pts = [[3.5, 2.0], [2.0, 2.0]]
    wp = tmp_path / "wp.json"
    wp.write_text(json.dumps(pts))
    doc = cli.json("run", "--plan", wp)
    for plan in (pts, [tuple(p) for p in pts]):
        r = sentinel.run(plan=plan)
        same_document(json.loads(r.to_json()), doc, keep_top_seconds=True)


def test_simulate_replays_a_run_like_cli(cli, tmp_path):
    run_file = tmp_path / "run.json"
    cli.run("run", "--nodes", 80, "--json", "--out", run_file)
    text = cli.json_text("simulate", "--waypoints", run_file)[:-1]
    assert sentinel.simulate(None, sentinel.Result.load(run_file)).to_json() == text
    assert sentinel.simulate(None, sentinel.run(nodes=80)).to_json() == text


def test_run_refuses_a_plan_for_another_scenario(cli, tmp_path):
    plan_file = tmp_path / "plan.json"
    cli.run("plan", SCENARIOS / "thesis-fig6.4.yaml", "--nodes", 60, "--json", "--out", plan_file)
    cli.error("run", SCENARIOS / "thesis-fig6.6.yaml", "--plan", plan_file)
    with pytest.raises(sentinel.InputError) as e:
        sentinel.run(SCENARIOS / "thesis-fig6.6.yaml", plan=sentinel.Result.load(plan_file))
    assert e.value.field == "plan"
    with pytest.raises(sentinel.InputError) as e:
        sentinel.run(plan=sentinel.Result.load(plan_file), nodes=50)
    assert e.value.field == "nodes"


def test_other_methods_ignore_the_closed_loop_section(cli, closed_loop_file):
    # the section is read only by `run` (docs/closed-loop.md "Settings")
    assert sentinel.value(closed_loop_file).to_json() == \
        cli.json_text("value", closed_loop_file)[:-1]
    a = sentinel.plan(closed_loop_file, nodes=80)
    b = cli.json("plan", closed_loop_file, "--nodes", 80)
    assert a.waypoints.tolist() == b["waypoints"]
    assert a["scenario"] == b["scenario"]


@pytest.mark.parametrize("name", sorted(p.name for p in SCENARIOS.glob("*.yaml")))
def test_run_every_documented_scenario_like_cli(cli, same_document, name):
    # `sentinel run FILE` (with the file's closed_loop section, if it has one) against
    # run(Scenario(FILE)); a file the CLI refuses is refused with the same message
    path = SCENARIOS / name
    proc = cli.run("run", path, "--json", check=False)
    if proc.returncode == 2:
        msg = proc.stderr.strip().splitlines()[-1].removeprefix("sentinel: ")
        with pytest.raises(sentinel.InputError) as e:
            sentinel.run(sentinel.Scenario(path))
        assert str(e.value) == msg
        return
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(proc.stdout)
    _not_cut_short(doc)
    r = sentinel.run(sentinel.Scenario(path))
    same_document(json.loads(r.to_json()), doc, keep_top_seconds=True)
    assert (sentinel.Scenario(path).closed_loop is not None) == \
        ("closed_loop:" in path.read_text())
