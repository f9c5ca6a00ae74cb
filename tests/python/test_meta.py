"""The suite's own comparisons are not vacuous: against a deliberately altered CLI document or
text they fail."""

import json

import pytest

from conftest import assert_same_document, mask_seconds_text, sentinel, strip_timing


@pytest.fixture(scope="module")
def plan_pair(cli):
    text = cli.json_text("plan", "--nodes", 120, "--seed", 2)
    return sentinel.plan(nodes=120, seed=2), json.loads(text), text


def _altered(doc, path, value):
    d = json.loads(json.dumps(doc))
    target = d
    for key in path[:-1]:
        target = target[key]
    target[path[-1]] = value
    return d


@pytest.mark.parametrize("path,value", [
    (("value", "distance"), 0.123),
    (("order",), [0, 1, 2]),
    (("trajectory", "t", 3), 99.0),
    (("trajectory", "evaders", 1, 2, 0), -1.0),
    (("settings", "seed"), 3),
    (("stats", "nodes"), 121),
    (("progress", 0, "distance"), 0.5),
    (("waypoints", 0, 1), 0.0),
    (("warnings",), ["x"]),
])
def test_an_altered_cli_document_is_caught(plan_pair, path, value):
    r, doc, _ = plan_pair
    mine = json.loads(r.to_json())
    assert_same_document(mine, doc)  # the real one matches
    with pytest.raises(AssertionError):
        assert_same_document(mine, _altered(doc, path, value))


def test_only_timing_is_ignored(plan_pair):
    r, doc, _ = plan_pair
    mine = json.loads(r.to_json())
    assert_same_document(mine, _altered(doc, ("stats", "seconds"), 12345.0))
    assert_same_document(mine, _altered(doc, ("progress", 0, "seconds"), 12345.0))
    stripped = strip_timing(doc)
    assert "seconds" not in stripped["stats"] and "nodes" in stripped["stats"]


def test_a_runs_game_time_is_compared(cli):
    doc = cli.json("run", "--nodes", 40)
    r = sentinel.run(nodes=40)
    mine = json.loads(r.to_json())
    assert_same_document(mine, doc, keep_top_seconds=True)
    with pytest.raises(AssertionError):
        assert_same_document(mine, _altered(doc, ("seconds",), doc["seconds"] + 1),
                             keep_top_seconds=True)


def test_masked_text_still_sees_other_numbers(plan_pair):
    r, _, text = plan_pair
    mine = r.to_json()
    assert mask_seconds_text(mine) == mask_seconds_text(text[:-1])
    d = json.loads(text)
    altered = text.replace(repr(d["value"]["distance"]), repr(d["value"]["distance"] + 1e-12), 1)
    assert altered != text
    assert mask_seconds_text(mine) != mask_seconds_text(altered[:-1])
    # and spacing or key order are seen too
    assert mask_seconds_text(mine) != mask_seconds_text(json.dumps(d))


def test_from_json_byte_check_is_not_trivial(cli):
    text = cli.json_text("value")[:-1]
    spaced = json.dumps(json.loads(text), indent=1)
    # from_json normalises: a text not in the CLI's form does not come back as itself...
    assert sentinel.Result.from_json(spaced).to_json() != spaced
    # ...so getting the CLI's own text back is a real check
    assert sentinel.Result.from_json(spaced).to_json() == text
