"""sentinel.Outcome ranks as games do: fewer escapes first, then the larger distance; math.inf
when no evader is captured (docs/python.md "Results", docs/json.md "value")."""

import math

import pytest

from conftest import SCENARIOS, sentinel

O = sentinel.Outcome


def test_fewer_escapes_first():
    assert O(0, 0.1).better_than(O(1, 5.0))
    assert not O(1, 5.0).better_than(O(0, 0.1))
    assert O(0, 0.1) > O(1, 5.0)
    assert O(1, 5.0) < O(0, 0.1)
    assert O(1, 0.1) > O(2, math.inf)


def test_then_larger_distance():
    assert O(0, 2.0).better_than(O(0, 1.0))
    assert O(0, 2.0) > O(0, 1.0)
    assert O(0, 1.0) < O(0, 2.0)
    assert not O(0, 1.0) > O(0, 2.0)
    assert not O(0, 2.0) < O(0, 1.0)
    assert O(1, 3.0) > O(1, 2.5)


def test_equal_outcomes_are_neither_better():
    a, b = O(1, 2.0), O(1, 2.0)
    assert a == b
    assert not a.better_than(b) and not b.better_than(a)
    assert not a < b and not a > b
    assert O(0, 1.0) != O(0, 1.5) and O(0, 1.0) != O(1, 1.0)


def test_attributes_and_infinite_distance():
    o = O(2, 0.75)
    assert (o.escapes, o.distance) == (2, 0.75)
    assert O(2).distance == math.inf
    # every evader escaped: no capture, distance inf, as the JSON's null
    all_escape = sentinel.Scenario(width=5, height=5, pursuer=(0.2, 0.2), pursuer_speed=1.0,
                                   evaders=[(2.6, 4.9)], evader_speed=1.0)
    r = sentinel.value(all_escape)
    assert r["value"]["distance"] is None
    assert r.value.escapes == 1 and r.value.distance == math.inf
    # an escape ranks below any game without one
    assert r.value < sentinel.value().value


def test_sorting_outcomes():
    outcomes = [O(1, 3.0), O(0, 0.5), O(2, math.inf), O(0, 1.5), O(1, 0.2)]
    ranked = sorted(outcomes, reverse=True)  # best first
    assert ranked == [O(0, 1.5), O(0, 0.5), O(1, 3.0), O(1, 0.2), O(2, math.inf)]
    assert max(outcomes) == O(0, 1.5)
    assert min(outcomes) == O(2, math.inf)


def test_result_values_rank_like_the_cli(cli):
    # k=1.25 loses evaders where k=1.5 does not: their value ranking matches the JSON's
    fast = sentinel.value()
    slow = sentinel.value(SCENARIOS / "slow-pursuer.yaml")
    docs = [cli.json("value")["value"], cli.json("value", SCENARIOS / "slow-pursuer.yaml")["value"]]
    key = [(d["escapes"], -(d["distance"] if d["distance"] is not None else math.inf))
           for d in docs]
    assert (fast.value > slow.value) == (key[0] < key[1])
    assert (fast.value.escapes, fast.value.distance) == (docs[0]["escapes"], docs[0]["distance"])


def test_repr_and_hash():
    assert repr(O(0, 0.5)) == "Outcome(escapes=0, distance=0.5)"
    assert repr(O(1)) == "Outcome(escapes=1, distance=inf)"
    assert hash(O(0, 0.5)) == hash(O(0, 0.5))
    assert len({O(0, 0.5), O(0, 0.5), O(1, 0.5)}) == 2


def test_comparing_with_something_else():
    with pytest.raises(TypeError):
        O(0, 1.0) < 3
    assert (O(0, 1.0) == 3) is False
