"""sentinel.Scenario: the built-in one, files, dicts, keywords, replace, equality, attributes
and repr (docs/python.md "Scenarios")."""

import json

import numpy as np
import pytest

from conftest import SCENARIOS, sentinel

SCENARIO_FILES = sorted(p.name for p in SCENARIOS.glob("*.yaml"))
BASE = dict(width=5, height=5, pursuer=(3.5, 2.5), pursuer_speed=1.5,
            evaders=[(0.5, 1), (0.5, 4)], evader_speed=1.0)


def test_builtin_equals_the_clis(cli):
    doc = cli.json("plan", "--nodes", 10)
    s = sentinel.Scenario()
    assert s.to_dict() == doc["scenario"]
    assert json.loads(s.to_json()) == doc["scenario"]
    assert s == sentinel.Scenario.builtin()
    assert s == sentinel.Scenario(None)
    assert s == sentinel.Scenario.from_dict(doc["scenario"])
    assert cli.json("value")["scenario"] == s.to_dict()


def test_robot_equals_the_clis_run_case(cli):
    doc = cli.json("run", "--nodes", 20)
    assert sentinel.Scenario.robot().to_dict() == doc["scenario"]
    assert sentinel.Scenario.robot() != sentinel.Scenario()


@pytest.mark.parametrize("name", SCENARIO_FILES)
def test_file_equals_the_clis_reading(cli, name):
    path = SCENARIOS / name
    doc = cli.json("value", path)
    s = sentinel.Scenario(path)
    assert s.to_dict() == doc["scenario"]
    assert s == sentinel.Scenario(str(path)) == sentinel.Scenario.load(path)
    assert s == sentinel.Scenario.from_text(path.read_text())
    assert s.warnings == doc["warnings"]
    # round trips
    assert sentinel.Scenario.from_dict(s.to_dict()) == s
    assert sentinel.Scenario(s.to_dict()) == s
    assert sentinel.Scenario.from_text(s.to_json()) == s
    # attributes against the file's schema
    d = doc["scenario"]
    assert (s.width, s.height) == (d["arena"]["width"], d["arena"]["height"])
    assert tuple(s.safe_center) == tuple(d["safe_house"]["center"])
    assert s.safe_radius == d["safe_house"]["radius"]
    assert tuple(s.pursuer) == tuple(d["pursuer"]["position"])
    assert s.pursuer_speed == d["pursuer"]["speed"]
    assert s.capture_radius == d["pursuer"]["capture_radius"]
    if "speeds" in d["evaders"]:  # a speed per evader: evader_speed is the fastest
        assert list(s.evader_speeds) == d["evaders"]["speeds"]
        assert s.evader_speed == max(d["evaders"]["speeds"])
    else:
        assert s.evader_speed == d["evaders"]["speed"]
        assert list(s.evader_speeds) == [d["evaders"]["speed"]] * len(d["evaders"]["positions"])
    assert s.evaders.tolist() == d["evaders"]["positions"]
    assert s.evader_count == len(d["evaders"]["positions"])
    assert s.time_step == d["simulation"]["time_step"]
    assert s.time_limit == d["simulation"]["time_limit"]
    fastest = max(d["evaders"]["speeds"]) if "speeds" in d["evaders"] else d["evaders"]["speed"]
    assert s.k == pytest.approx(d["pursuer"]["speed"] / fastest, rel=1e-15)
    assert s.closed_loop is None


def test_json_file_equals_yaml_file(tmp_path):
    s = sentinel.Scenario(SCENARIOS / "thesis-fig6.10.yaml")
    path = tmp_path / "s.json"
    path.write_text(s.to_json())
    assert sentinel.Scenario(path) == s


def test_keywords_fill_the_schemas_defaults(cli, tmp_path):
    s = sentinel.Scenario(**BASE)
    # the same scenario as a minimal file, read by the CLI
    path = tmp_path / "minimal.yaml"
    path.write_text("arena: {width: 5, height: 5}\n"
                    "pursuer: {position: [3.5, 2.5], speed: 1.5}\n"
                    "evaders: {speed: 1.0, positions: [[0.5, 1], [0.5, 4]]}\n")
    doc = cli.json("value", path)
    assert s.to_dict() == doc["scenario"]
    # README: safe house (W, H/2), radius W/4; r = 0; time_step 0.03 max(W,H)/vP; 200 s
    assert tuple(s.safe_center) == (5.0, 2.5) and s.safe_radius == 1.25
    assert s.capture_radius == 0.0
    assert s.time_step == pytest.approx(0.03 * 5 / 1.5)
    assert s.time_limit == 200.0


def test_every_keyword_field(cli, tmp_path):
    s = sentinel.Scenario(width=6, height=4, safe_center=(6, 2), safe_radius=1.0,
                          pursuer=(5, 2), pursuer_speed=2.0, capture_radius=0.2,
                          evaders=np.array([[0.0, 0.5], [0.0, 3.5], [0.0, 2.0]]),
                          evader_speed=1.0, time_step=0.05, time_limit=50)
    d = s.to_dict()
    assert d == {"arena": {"width": 6.0, "height": 4.0},
                 "safe_house": {"center": [6.0, 2.0], "radius": 1.0},
                 "pursuer": {"position": [5.0, 2.0], "speed": 2.0, "capture_radius": 0.2},
                 "evaders": {"speed": 1.0, "positions": [[0.0, 0.5], [0.0, 3.5], [0.0, 2.0]]},
                 "simulation": {"time_step": 0.05, "time_limit": 50.0}}
    path = tmp_path / "s.json"
    path.write_text(json.dumps(d))
    assert cli.json("value", path)["scenario"] == d
    assert sentinel.value(s).to_json() == cli.json_text("value", path)[:-1]


def test_keywords_equal_the_dict_form():
    d = sentinel.Scenario(**BASE).to_dict()
    assert sentinel.Scenario(d) == sentinel.Scenario(**BASE)
    assert sentinel.Scenario(**{**BASE, "evaders": [[0.5, 1], [0.5, 4]]}) == \
        sentinel.Scenario(**BASE)


def test_replace_k_sets_pursuer_speed():
    s = sentinel.Scenario()
    t = s.replace(k=2.0)
    assert t.pursuer_speed == 2.0 * s.evader_speed
    assert t.k == 2.0
    assert s.pursuer_speed == 1.5  # the original is unchanged
    assert t != s
    assert t.replace(k=1.5) == s
    slow = s.replace(evader_speed=0.5).replace(k=3)
    assert slow.pursuer_speed == 1.5 and slow.evader_speed == 0.5


def test_replace_changes_only_the_field_given():
    s = sentinel.Scenario(SCENARIOS / "thesis-fig6.10.yaml")
    t = s.replace(capture_radius=0.3)
    d, e = s.to_dict(), t.to_dict()
    assert e["pursuer"]["capture_radius"] == 0.3
    e["pursuer"]["capture_radius"] = d["pursuer"]["capture_radius"]
    assert d == e
    moved = s.replace(pursuer=(3.0, 2.0), evaders=[(0, 1), (0, 2)])
    assert moved.evader_count == 2 and tuple(moved.pursuer) == (3.0, 2.0)


def test_replace_keeps_the_value_the_cli_gives(cli, tmp_path):
    t = sentinel.Scenario().replace(k=2.0)
    path = tmp_path / "k2.json"
    path.write_text(t.to_json())
    assert sentinel.value(t).to_json() == cli.json_text("value", path)[:-1]


def test_equality():
    a = sentinel.Scenario(**BASE)
    b = sentinel.Scenario(**BASE)
    assert a == b and not (a != b)
    assert a != sentinel.Scenario(**{**BASE, "pursuer_speed": 1.6})
    assert a != "not a scenario"


def test_attributes_are_read_only():
    s = sentinel.Scenario()
    for name in ("width", "height", "safe_center", "safe_radius", "pursuer", "pursuer_speed",
                 "capture_radius", "evaders", "evader_speed", "time_step", "time_limit", "k",
                 "evader_count", "warnings", "closed_loop"):
        getattr(s, name)
        with pytest.raises(AttributeError):
            setattr(s, name, 1)


def test_repr():
    r = repr(sentinel.Scenario())
    assert r.startswith("<sentinel.Scenario") and r.endswith(">")
    assert "5 x 5" in r and "k = 1.5" in r and "2 evaders" in r and "r = 0" in r
    one = repr(sentinel.Scenario(**{**BASE, "evaders": [(0.5, 1)], "capture_radius": 0.25}))
    assert "1 evader" in one and "evaders" not in one and "r = 0.25" in one


def test_warnings_are_what_check_warns_of(cli, tmp_path):
    path = tmp_path / "w.yaml"
    path.write_text("arena: {width: 5.0, height: 5.0}\n"
                    "pursuer: {position: [3.5, 2.5], speed: 1.5}\n"
                    "evaders: {speed: 1.0, positions: [[2.0, 4.0], [0.0, 1.0]]}\n")
    proc = cli.run("check", path)
    s = sentinel.Scenario(path)
    assert len(s.warnings) == 1
    assert s.warnings[0] in proc.stderr
    assert sentinel.Scenario().warnings == []
    assert sentinel.value(s).warnings == cli.json("value", path)["warnings"]


def test_closed_loop_section(closed_loop_file):
    s = sentinel.Scenario(closed_loop_file)
    cl = s.closed_loop
    assert isinstance(cl, dict)
    assert cl["control_rate"] == 40
    assert cl["replan"]["rate"] == 0.5 and cl["replan"]["nodes"] == 30
    assert cl["evader_policies"] == ["1=straight"]
    assert cl["motion_capture"]["position_noise"] == 0.001
    assert "closed_loop" in s.to_dict()
    assert sentinel.Scenario.from_dict(s.to_dict()) == s
    # the game itself is the file's without the section
    plain = sentinel.Scenario(SCENARIOS / "thesis-fig6.4.yaml")
    d = s.to_dict()
    del d["closed_loop"]
    assert d == plain.to_dict()
    assert s != plain


def test_closed_loop_section_restating_a_default_is_still_the_files(tmp_path):
    # docs/python.md: `closed_loop` is "the file's closed-loop section as a dict, or None";
    # a file that has a section has one, even if it sets a value to its default
    path = tmp_path / "cl.yaml"
    path.write_text((SCENARIOS / "thesis-fig6.4.yaml").read_text() +
                    "closed_loop:\n  control_rate: 50\n")
    s = sentinel.Scenario(path)
    assert s.closed_loop is not None
    assert s.closed_loop["control_rate"] == 50


def test_bad_closed_loop_section_is_named(tmp_path):
    path = tmp_path / "cl.yaml"
    path.write_text((SCENARIOS / "thesis-fig6.4.yaml").read_text() +
                    "closed_loop:\n  control_rate: -5\n")
    with pytest.raises(sentinel.InputError) as e:
        sentinel.run(sentinel.Scenario(path))
    assert "control_rate" in e.value.field
    path.write_text((SCENARIOS / "thesis-fig6.4.yaml").read_text() +
                    "closed_loop:\n  bogus: 1\n")
    with pytest.raises(sentinel.InputError) as e:
        sentinel.Scenario(path)
    assert "bogus" in e.value.field


def test_a_vehicle_by_keyword_is_the_files_and_flies_with_headings(cli, tmp_path):
    # docs/model.md §7: heading= and turn_radius= are pursuer.heading and pursuer.turn_radius.
    v = sentinel.Scenario(**BASE, capture_radius=0.1, heading=2.0, turn_radius=0.4)
    assert (v.heading, v.turn_radius) == (2.0, 0.4)
    assert "ρ = 0.4" in repr(v)
    path = tmp_path / "v.json"
    path.write_text(v.to_json())
    assert sentinel.Scenario(str(path)) == v
    r = sentinel.value(v)
    assert r.to_json() + "\n" == cli.json_text("value", path)
    h = r.trajectory.heading
    assert h.shape == r.trajectory.t.shape and h[0] == 2.0
    assert not h.flags.writeable
    assert sentinel.Result.from_json(r.to_json()).to_json() == r.to_json()
    point = v.replace(turn_radius=None, heading=None)
    assert point.turn_radius is None and point.heading is None
    assert point == sentinel.Scenario(**BASE, capture_radius=0.1)
    assert sentinel.value(point).trajectory.heading is None


def test_vehicle_fields_are_named_and_what_cannot_steer_one_says_so():
    with pytest.raises(sentinel.InputError) as e:
        sentinel.Scenario(**BASE, turn_radius=0.4)
    assert e.value.field == "heading"
    with pytest.raises(sentinel.InputError) as e:
        sentinel.Scenario(**BASE, heading=1.0, turn_radius=-1)
    assert e.value.field == "turn_radius"
    v = sentinel.Scenario(**BASE, heading=1.0, turn_radius=0.4)
    assert sentinel.plan(v, nodes=30).trajectory.heading is not None
    with pytest.raises(sentinel.InputError) as e:
        sentinel.optimize(v, nodes=10)
    assert e.value.field == "pursuer.turn_radius"
