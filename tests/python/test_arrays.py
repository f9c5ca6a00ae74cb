"""NumPy arrays: documented shapes and dtypes, read-only views of the Result's own samples
(their .base is the Result, which they keep alive), no copy on access, values equal to the
JSON's (docs/python.md "Results")."""

import gc
import json
import sys
import weakref

import numpy as np
import pytest

from conftest import SCENARIOS, sentinel


@pytest.fixture(scope="module")
def big_plan():
    # three evaders, a small time step: a trajectory of many samples
    s = sentinel.Scenario(SCENARIOS / "thesis-fig6.10.yaml").replace(time_step=0.05)
    return sentinel.plan(s, nodes=250, seed=2)


def _all_kinds():
    return {
        "value": sentinel.value(SCENARIOS / "thesis-fig6.10.yaml"),
        "simulation": sentinel.simulate(None, [[2, 3], [1, 2]]),
        "plan": sentinel.plan(nodes=120),
        "run": sentinel.run(nodes=60),
    }


def test_trajectory_shapes_and_dtypes(big_plan):
    tr = big_plan.trajectory
    n = tr.t.shape[0]
    m = big_plan.scenario.evader_count
    assert m == 3 and n > 100
    assert tr.t.shape == (n,)
    assert tr.pursuer.shape == (n, 2)
    assert tr.evaders.shape == (m, n, 2)
    for a in (tr.t, tr.pursuer, tr.evaders):
        assert a.dtype == np.float64
        assert isinstance(a, np.ndarray)
    assert np.all(np.diff(tr.t) >= 0)


@pytest.mark.parametrize("kind", ["value", "simulation", "plan", "run"])
def test_every_kinds_trajectory_equals_its_json(kind):
    r = _all_kinds()[kind]
    doc = json.loads(r.to_json())
    tr = r.trajectory
    assert np.array_equal(tr.t, np.array(doc["trajectory"]["t"]))
    assert np.array_equal(tr.pursuer, np.array(doc["trajectory"]["pursuer"]))
    assert np.array_equal(tr.evaders, np.array(doc["trajectory"]["evaders"]))
    assert tr.t.tolist() == doc["trajectory"]["t"]  # number for number
    assert tr.evaders.shape[0] == r.scenario.evader_count


def test_trajectory_equals_the_clis(cli, big_plan, tmp_path):
    path = tmp_path / "s.json"
    path.write_text(big_plan.scenario.to_json())
    doc = cli.json("plan", path, "--nodes", 250, "--seed", 2)
    tr = big_plan.trajectory
    assert tr.t.tolist() == doc["trajectory"]["t"]
    assert tr.pursuer.tolist() == doc["trajectory"]["pursuer"]
    assert tr.evaders.tolist() == doc["trajectory"]["evaders"]


def test_arrays_are_read_only(big_plan):
    tr = big_plan.trajectory
    for a in (tr.t, tr.pursuer, tr.evaders):
        assert not a.flags.writeable
        with pytest.raises(ValueError):
            a[0] = 0.0
        with pytest.raises(ValueError):
            a.flags.writeable = True
    with pytest.raises(ValueError):
        tr.pursuer[:, 0] += 1
    with pytest.raises(ValueError):
        np.copyto(tr.evaders, 0.0)
    # the Result is unchanged
    assert json.loads(big_plan.to_json())["trajectory"]["t"] == tr.t.tolist()


def test_arrays_are_views_of_the_result(big_plan):
    tr = big_plan.trajectory
    for a in (tr.t, tr.pursuer, tr.evaders):
        assert not a.flags.owndata
        base = a
        while isinstance(base, np.ndarray) and base.base is not None:
            base = base.base
        assert base is big_plan


def test_two_accesses_share_memory(big_plan):
    a, b = big_plan.trajectory, big_plan.trajectory
    assert np.shares_memory(a.t, b.t)
    assert np.shares_memory(a.pursuer, b.pursuer)
    assert np.shares_memory(a.evaders, b.evaders)
    assert a.pursuer.ctypes.data == b.pursuer.ctypes.data
    assert a.evaders.ctypes.data == b.evaders.ctypes.data
    # evaders[i] is a view too
    assert np.shares_memory(a.evaders[1], b.evaders)


def test_to_json_writes_the_arrays_samples(big_plan):
    # nothing copied: to_json reads the same buffer the arrays show
    tr = big_plan.trajectory
    doc = json.loads(big_plan.to_json())
    assert doc["trajectory"]["pursuer"] == tr.pursuer.tolist()
    assert big_plan["trajectory"]["evaders"] == tr.evaders.tolist()


def test_arrays_keep_the_result_alive():
    r = sentinel.plan(nodes=200, seed=5)
    expected = json.loads(r.to_json())["trajectory"]
    ref = weakref.ref(r) if hasattr(type(r), "__weakref__") else None
    tr = r.trajectory
    t, pursuer, evaders = tr.t, tr.pursuer, tr.evaders
    del r, tr
    gc.collect()
    # churn the allocator so that freed memory would be overwritten
    junk = [sentinel.plan(nodes=100, seed=s).trajectory.evaders.copy() for s in range(3)]
    junk += [np.full(100000, 7.0) for _ in range(10)]
    assert t.tolist() == expected["t"]
    assert pursuer.tolist() == expected["pursuer"]
    assert evaders.tolist() == expected["evaders"]
    if ref is not None:
        assert ref() is not None  # the arrays keep it alive
    del t, pursuer, junk
    gc.collect()
    assert evaders.tolist() == expected["evaders"]


def test_views_hold_the_result_and_let_it_go():
    # each live view holds one reference to the Result (its base); dropping it drops that
    r = sentinel.plan(nodes=100)
    gc.collect()
    before = sys.getrefcount(r)
    a = r.trajectory.pursuer
    gc.collect()
    assert sys.getrefcount(r) == before + 1
    b = a[1:]  # a view of the view: holds the first view, not a copy
    assert np.shares_memory(a, b)
    del a
    gc.collect()
    assert sys.getrefcount(r) == before + 1
    del b
    gc.collect()
    assert sys.getrefcount(r) == before


def test_large_trajectory_is_not_copied_on_access():
    # a long game: tens of thousands of samples; reading the arrays must not allocate a copy
    s = sentinel.Scenario(SCENARIOS / "thesis-fig6.12.yaml").replace(time_step=0.01)
    r = sentinel.plan(s, nodes=30)
    n = r.trajectory.t.shape[0]
    assert n > 2000
    # refcount of the Result grows with each live view: they hold it, not a copy
    before = sys.getrefcount(r)
    views = [r.trajectory.evaders for _ in range(5)]
    assert sys.getrefcount(r) >= before + 5
    assert all(np.shares_memory(v, views[0]) for v in views)


def test_waypoints_shape_and_dtype(cli):
    r = sentinel.plan(nodes=200, seed=3)
    doc = cli.json("plan", "--nodes", 200, "--seed", 3)
    w = r.waypoints
    assert isinstance(w, np.ndarray)
    assert w.dtype == np.float64
    assert w.ndim == 2 and w.shape == (len(doc["waypoints"]), 2)
    assert w.tolist() == doc["waypoints"]
    sim = sentinel.simulate(None, [[2, 3], [1, 2], [1.5, 1]])
    assert sim.waypoints.shape == (3, 2)
    empty = sentinel.simulate(None, [])
    assert empty.waypoints.shape == (0, 2) and empty.waypoints.dtype == np.float64


def test_scenario_evaders_array():
    s = sentinel.Scenario(SCENARIOS / "thesis-fig6.10.yaml")
    e = s.evaders
    assert isinstance(e, np.ndarray)
    assert e.shape == (3, 2) and e.dtype == np.float64
    assert e.tolist() == s.to_dict()["evaders"]["positions"]
    # changing the array does not change the (read-only) scenario
    if e.flags.writeable:
        e[0, 0] = 4.9
    assert s.evaders.tolist() == s.to_dict()["evaders"]["positions"]
    one = sentinel.Scenario(width=5, height=5, pursuer=(3.5, 2.5), pursuer_speed=1.5,
                            evaders=[(0.5, 1)], evader_speed=1.0)
    assert one.evaders.shape == (1, 2)


def test_map_grid_shapes_rows_not_columns():
    r = sentinel.map(grid="6x3")
    g = r.grid
    assert g.x.shape == (6,) and g.y.shape == (3,)
    assert g.escapes.shape == (3, 6) and g.distance.shape == (3, 6)
    assert g.distance.dtype == np.float64 and g.x.dtype == np.float64
    assert np.issubdtype(g.escapes.dtype, np.integer)
    # row 0 is the bottom
    assert g.y[0] < g.y[-1] and g.x[0] < g.x[-1]
    cells = r["map"]["cells"]
    cell = next(c for c in cells if c["column"] == 4 and c["row"] == 1)
    assert g.escapes[1, 4] == (cell["value"]["escapes"] if cell["value"] else -1)


def test_runs_planned_trajectory_stays_json():
    r = sentinel.run(nodes=60)
    tr = r.trajectory
    assert tr.t.shape[0] == len(r["series"]["t"])  # a sample per control instant
    assert tr.evaders.shape == (r.scenario.evader_count, tr.t.shape[0], 2)
    assert isinstance(r["planned"]["trajectory"]["t"], list)
