"""map() gives `sentinel map --json`'s map (map.seconds, wall time, left out), and its grid
arrays have the documented shapes, with rows != columns."""

import json
import math

import numpy as np
import pytest

from conftest import SCENARIOS, sentinel


def _same(cli, same_document, cli_args, scenario=None, **kwargs):
    doc = cli.json("map", *cli_args)
    r = sentinel.map(scenario, **kwargs)
    assert r.kind == "map"
    same_document(json.loads(r.to_json()), doc)
    return r, doc


@pytest.mark.parametrize("grid", [(5, 3), "5x3", [5, 3]])
def test_map_pursuer_value(cli, same_document, grid):
    _same(cli, same_document, ["--grid", "5x3"], grid=grid)


def test_map_square_grid_int(cli, same_document):
    _same(cli, same_document, ["--grid", 4], grid=4)


def test_map_evader(cli, same_document):
    path = SCENARIOS / "slow-pursuer.yaml"
    r, doc = _same(cli, same_document, [path, "--vary", "evader:1", "--grid", "4x6"],
                   scenario=path, vary="evader:1", grid=(4, 6))
    assert r["map"]["evader"] == 1


def test_map_parameters_dict_equals_cli_text(cli, same_document):
    r, doc = _same(cli, same_document, ["--vary", "k=1.1:2,r=0:0.5", "--grid", "4x3"],
                   vary={"k": (1.1, 2.0), "r": (0, 0.5)}, grid=(4, 3))
    assert [p["name"] for p in r["map"]["parameters"]] == ["k", "r"]
    # the same as the text form
    text_form = sentinel.map(vary="k=1.1:2,r=0:0.5", grid="4x3")
    same_document(json.loads(text_form.to_json()), doc)


def test_map_one_parameter(cli, same_document):
    r, doc = _same(cli, same_document, ["--vary", "r=0:0.5", "--grid", 5],
                   vary={"r": [0, 0.5]}, grid=5)
    g = r.grid
    assert g.x.shape == (5,) and g.y.shape == (1,)
    assert g.escapes.shape == (1, 5) and g.distance.shape == (1, 5)


def test_map_parameter_ranges_really_matter(cli):
    a = sentinel.map(vary={"k": (1.1, 2.0)}, grid=4)
    b = sentinel.map(vary={"k": (1.2, 2.0)}, grid=4)
    assert a["map"]["cells"] != b["map"]["cells"]


def test_map_method_plan(cli, same_document):
    r, doc = _same(cli, same_document,
                   ["--grid", "3x2", "--method", "plan", "--nodes", 40, "--seed", 2,
                    "--threads", 1],
                   grid=(3, 2), method="plan", nodes=40, seed=2, threads=1)
    assert r["map"]["method"] == "plan"
    assert r["map"]["planner"]["max_nodes"] == 40


def test_map_grid_arrays_pursuer(cli):
    columns, rows = 5, 3
    doc = cli.json("map", "--grid", f"{columns}x{rows}")
    r = sentinel.map(grid=(columns, rows))
    g = r.grid
    assert isinstance(g, sentinel.MapGrid)
    assert g.x.shape == (columns,) and g.y.shape == (rows,)
    assert g.escapes.shape == (rows, columns) and g.distance.shape == (rows, columns)
    assert g.x.dtype == np.float64 and g.y.dtype == np.float64
    assert g.distance.dtype == np.float64
    assert np.issubdtype(g.escapes.dtype, np.integer)
    W, H = r.scenario.width, r.scenario.height
    assert np.allclose(g.x, (np.arange(columns) + 0.5) * W / columns)
    assert np.allclose(g.y, (np.arange(rows) + 0.5) * H / rows)
    # every cell against the CLI's JSON: row-major from the bottom left
    for cell in doc["map"]["cells"]:
        c, rw = cell["column"], cell["row"]
        assert (g.x[c], g.y[rw]) == tuple(cell["at"])
        v = cell["value"]
        if v is None:
            assert g.escapes[rw, c] == -1 and math.isnan(g.distance[rw, c])
        else:
            assert g.escapes[rw, c] == v["escapes"]
            if v["distance"] is None:
                assert math.isnan(g.distance[rw, c])
            else:
                assert g.distance[rw, c] == v["distance"]


def test_map_grid_marks_cells_outside_the_model(cli):
    # varying an evader's start puts some cells inside the safe house: escapes -1, NaN
    r = sentinel.map(vary="evader:0", grid=(6, 4))
    g = r.grid
    invalid = [c for c in r["map"]["cells"] if c["value"] is None]
    assert invalid, "expected cells inside the safe house"
    for c in invalid:
        assert g.escapes[c["row"], c["column"]] == -1
        assert math.isnan(g.distance[c["row"], c["column"]])


def test_map_grid_arrays_parameters(cli):
    r = sentinel.map(vary={"k": (1.1, 2.0), "r": (0, 0.5)}, grid=(4, 3))
    g = r.grid
    assert g.x.shape == (4,) and g.y.shape == (3,)
    assert g.escapes.shape == (3, 4)
    assert np.allclose(g.x, np.linspace(1.1, 2.0, 4))
    assert np.allclose(g.y, np.linspace(0.0, 0.5, 3))


def test_map_has_no_value_and_grid_only_for_maps():
    r = sentinel.map(grid=3)
    assert r.value is None
    assert sentinel.value().grid is None


def test_map_parameter_range_overflowing_is_not_a_numerical_error(cli):
    # `sentinel map --vary k=1.1:1e308 --grid 3 --json` exits 0 (its last cell is invalid);
    # the module must not fail where the CLI does not: a NumericalError is a bug
    # (docs/python.md "Errors"). An InputError would be a fair answer too.
    proc = cli.run("map", "--vary", "k=1.1:1e308", "--grid", 3, "--json", check=False)
    try:
        r = sentinel.map(vary={"k": (1.1, 1e308)}, grid=3)
    except sentinel.InputError:
        return
    except sentinel.NumericalError as e:
        pytest.fail(f"NumericalError where the CLI exits {proc.returncode}: {e}")
    assert proc.returncode == 0
    assert json.loads(r.to_json())["map"]["cells"] == json.loads(proc.stdout)["map"]["cells"]


def test_map_over_the_turn_radius_is_the_cli_map(cli, same_document, tmp_path):
    # vary={"turn_radius": (0, 1)}: the CLI's --vary turn_radius=0:1 (docs/maps.md).
    scenario = SCENARIOS / "vehicle.yaml"
    doc = cli.json("map", scenario, "--vary", "turn_radius=0:1", "--grid", "6")
    r = sentinel.map(str(scenario), vary={"turn_radius": (0, 1)}, grid=6)
    same_document(json.loads(r.to_json()), doc)
    with pytest.raises(sentinel.InputError, match="^vary turn_radius = "):
        sentinel.map(sentinel.Scenario(), vary={"turn_radius": (0, 1)}, grid=6)
