"""Result.to_json() is the CLI's --json text (without its final newline), for every kind;
from_json / load read the CLI's text back to the same bytes; save writes what --json --out
writes; the module's own results round-trip."""

import json

import pytest

from conftest import SCENARIOS, mask_seconds_text, sentinel

# One CLI call per kind of result, small enough to be quick. (args, module call)
KINDS = {
    "value": (["value", SCENARIOS / "thesis-fig6.10.yaml"],
              lambda: sentinel.value(SCENARIOS / "thesis-fig6.10.yaml")),
    "simulation": (["simulate", "--waypoints", "[[2,3],[1,2]]"], None),
    "plan": (["plan", "--nodes", 150, "--seed", 2],
             lambda: sentinel.plan(nodes=150, seed=2)),
    "plan-tree-snapshots": (["plan", SCENARIOS / "thesis-fig6.12.yaml", "--nodes", 120,
                             "--tree", "--snapshots", "30,90"],
                            lambda: sentinel.plan(SCENARIOS / "thesis-fig6.12.yaml", nodes=120,
                                                  tree=True, snapshots=[30, 90])),
    "optimization": (["optimize", "--nodes", 40, "--intervals", 5, "--max-refinements", 1],
                     lambda: sentinel.optimize(nodes=40, intervals=5, max_refinements=1)),
    "run": (["run", "--trials", 2], lambda: sentinel.run(trials=2)),
    "map": (["map", "--grid", "4x3", "--vary", "evader:0"],
            lambda: sentinel.map(vary="evader:0", grid=(4, 3))),
}


@pytest.fixture(scope="module")
def cli_texts(cli, tmp_path_factory):
    out = {}
    tmp = tmp_path_factory.mktemp("kinds")
    wp = tmp / "wp.json"
    wp.write_text("[[2,3],[1,2]]")
    for name, (args, _) in KINDS.items():
        args = [wp if a == "[[2,3],[1,2]]" else a for a in args]
        out[name] = cli.json_text(*args)
    return out


def _module_result(name, tmp_path):
    if name == "simulation":
        return sentinel.simulate(None, [[2, 3], [1, 2]])
    return KINDS[name][1]()


@pytest.mark.parametrize("name", list(KINDS))
def test_from_json_of_cli_text_gives_its_bytes_back(cli_texts, name):
    text = cli_texts[name]
    assert text.endswith("\n")
    r = sentinel.Result.from_json(text)
    assert r.to_json() == text[:-1]
    # also without the newline, as bytes and as a dict
    assert sentinel.Result.from_json(text[:-1]).to_json() == text[:-1]
    assert sentinel.Result.from_json(text.encode()).to_json() == text[:-1]
    assert sentinel.Result.from_json(json.loads(text)).to_json() == text[:-1]


@pytest.mark.parametrize("name", list(KINDS))
def test_load_of_a_cli_file(cli, name, tmp_path, cli_texts):
    text = cli_texts[name]
    path = tmp_path / "result.json"
    path.write_text(text)
    assert sentinel.Result.load(path).to_json() == text[:-1]
    assert sentinel.Result.load(str(path)).to_json() == text[:-1]


@pytest.mark.parametrize("name", list(KINDS))
def test_module_to_json_is_cli_text_modulo_timing(cli_texts, name, tmp_path):
    text = cli_texts[name]
    r = _module_result(name, tmp_path)
    mine = r.to_json()
    assert "\n" not in mine
    assert mask_seconds_text(mine) == mask_seconds_text(text[:-1])
    if name in ("value", "simulation"):
        assert mine == text[:-1]  # no timing field at all: byte for byte


@pytest.mark.parametrize("name", list(KINDS))
def test_round_trip_of_module_results(name, tmp_path):
    r = _module_result(name, tmp_path)
    text = r.to_json()
    again = sentinel.Result.from_json(text)
    assert again.to_json() == text
    assert again.kind == r.kind
    assert sentinel.Result.from_json(r.to_dict()).to_json() == text


@pytest.mark.parametrize("name", list(KINDS))
def test_to_dict_and_keys_are_the_document(name, tmp_path):
    r = _module_result(name, tmp_path)
    doc = json.loads(r.to_json())
    assert r.to_dict() == doc
    assert sorted(r.keys()) == sorted(doc.keys())
    for key in doc:
        assert key in r
        assert r[key] == doc[key], key
    assert "no-such-member" not in r
    with pytest.raises(KeyError):
        r["no-such-member"]
    assert r.kind == doc["kind"]
    assert r.method == doc.get("method")


def test_save_writes_what_json_out_writes(cli, tmp_path):
    # value: deterministic, so the module's own result must save the CLI's bytes
    cli_file = tmp_path / "cli.json"
    cli.run("value", SCENARIOS / "thesis-fig6.14.yaml", "--json", "--out", cli_file)
    mine = tmp_path / "mine.json"
    sentinel.value(SCENARIOS / "thesis-fig6.14.yaml").save(mine)
    assert mine.read_bytes() == cli_file.read_bytes()
    # plan: a CLI file loaded and saved again is the same file
    plan_file = tmp_path / "plan.json"
    cli.run("plan", "--nodes", 100, "--tree", "--json", "--out", plan_file)
    again = tmp_path / "again.json"
    sentinel.Result.load(plan_file).save(str(again))
    assert again.read_bytes() == plan_file.read_bytes()
    # the module's own plan: its to_json and a newline
    p = sentinel.plan(nodes=100)
    own = tmp_path / "own.json"
    p.save(own)
    assert own.read_bytes() == (p.to_json() + "\n").encode()
    cli_plain = tmp_path / "cli-plain.json"
    cli.run("plan", "--nodes", 100, "--json", "--out", cli_plain)
    assert mask_seconds_text(own.read_text()) == mask_seconds_text(cli_plain.read_text())


def test_to_json_indent_is_the_same_document():
    r = sentinel.value()
    indented = r.to_json(indent=2)
    assert "\n" in indented
    assert json.loads(indented) == json.loads(r.to_json())
    assert r.to_json(indent=None) == r.to_json()


def test_trajectory_member_is_the_arrays(tmp_path):
    r = sentinel.plan(nodes=150, seed=2)
    doc = json.loads(r.to_json())
    assert r["trajectory"] == doc["trajectory"]
    tr = r.trajectory
    assert tr.t.tolist() == doc["trajectory"]["t"]
    assert tr.pursuer.tolist() == doc["trajectory"]["pursuer"]
    assert tr.evaders.tolist() == doc["trajectory"]["evaders"]


def test_from_json_refuses_other_formats_by_name(cli):
    doc = cli.json("value")
    doc["format"] = "sentinel/0"
    with pytest.raises(sentinel.InputError) as e:
        sentinel.Result.from_json(json.dumps(doc))
    assert "sentinel/0" in str(e.value)
    assert sentinel.JSON_FORMAT == "sentinel/2"


def test_result_scenario_is_the_documents(cli):
    doc = cli.json("value", SCENARIOS / "thesis-fig6.8.yaml")
    r = sentinel.Result.from_json(doc)
    assert r.scenario == sentinel.Scenario(SCENARIOS / "thesis-fig6.8.yaml")
    assert r.scenario.to_dict() == doc["scenario"]
