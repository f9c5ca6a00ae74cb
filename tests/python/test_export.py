"""`sentinel export` against an independent geodesy library: PROJ (pyproj, Debian's
python3-pyproj), not GeographicLib, which the tool uses. A game on a 10 km arena is played and
exported; every coordinate the tool writes is what PROJ's topocentric conversion of the same
arena point gives, to a centimetre, and every course is PROJ's geodesic azimuth along the path.
docs/export.md."""

import csv
import io
import json
import math

import pytest

from conftest import sentinel

try:  # Debian's python3-pyproj (scripts/install-deps); without it only its checks skip
    import pyproj
    from pyproj.enums import TransformDirection
except ImportError:  # pragma: no cover
    pyproj = None

needs_proj = pytest.mark.skipif(pyproj is None, reason="no pyproj: the independent geodesy "
                                "check was NOT run")

ORIGIN = (-33.8688, 151.2093, 58.0)  # latitude, longitude, metres above the ellipsoid
GEOD = pyproj.Geod(ellps="WGS84") if pyproj else None

SCENARIO = """\
arena: {width: 10000, height: 10000}
safe_house: {center: [10000, 5000], radius: 1000}
pursuer: {position: [8000, 5000], speed: 30, capture_radius: 40}
evaders: {speed: 15, positions: [[0, 9500], [0, 600]]}
simulation: {time_limit: 2000}
"""


def topocentric(origin):
    lat, lon, h = origin
    return pyproj.Transformer.from_pipeline(
        "+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad +step +proj=cart "
        f"+ellps=WGS84 +step +proj=topocentric +ellps=WGS84 +lat_0={lat} +lon_0={lon} +h_0={h}")


def metres_apart(lon1, lat1, lon2, lat2):
    return GEOD.inv(lon1, lat1, lon2, lat2)[2]


@pytest.fixture(scope="module")
def played(cli, tmp_path_factory):
    d = tmp_path_factory.mktemp("export")
    (d / "far.yaml").write_text(SCENARIO)
    cli.run("value", d / "far.yaml", "--json", "--out", d / "value.json")
    result = json.loads((d / "value.json").read_text())
    span = max(max(abs(x), abs(y)) for x, y in result["trajectory"]["pursuer"])
    assert span > 5000, "the game should cover kilometres"
    return d, result


def origin_text():
    return ",".join(str(v) for v in ORIGIN)


@needs_proj
def test_geojson_coordinates_are_projs_to_a_centimetre(cli, played):
    d, result = played
    out = cli.run("export", d / "value.json", "--format", "geojson", "--origin", origin_text())
    doc = json.loads(out.stdout)
    to_enu = topocentric(ORIGIN)
    paths = {"pursuer": result["trajectory"]["pursuer"]}
    for i, path in enumerate(result["trajectory"]["evaders"]):
        paths[f"evader {i}"] = path
    checked = 0
    for feature in doc["features"]:
        props = feature["properties"]
        name = props["role"] if props["role"] == "pursuer" else f"{props['role']} {props.get('evader')}"
        if name not in paths:
            continue
        coordinates = feature["geometry"]["coordinates"]
        assert len(coordinates) == len(paths[name])
        for (lon, lat), (x, y) in zip(coordinates, paths[name]):
            lon_p, lat_p, _ = to_enu.transform(x, y, 0.0, direction=TransformDirection.INVERSE)
            assert metres_apart(lon, lat, lon_p, lat_p) < 0.01, (name, x, y)
            checked += 1
    assert checked == 3 * len(result["trajectory"]["t"])
    # The safe house: its ring is the circle of the arena, vertex by vertex, as PROJ places it.
    house = next(f for f in doc["features"] if f["properties"]["role"] == "safe_house")
    ring = house["geometry"]["coordinates"][0]
    for k, (lon, lat) in enumerate(ring):
        a = 2 * math.pi * (k % (len(ring) - 1)) / (len(ring) - 1)
        x, y = 10000 + 1000 * math.cos(a), 5000 + 1000 * math.sin(a)
        lon_p, lat_p, _ = to_enu.transform(x, y, 0.0, direction=TransformDirection.INVERSE)
        assert metres_apart(lon, lat, lon_p, lat_p) < 0.01, k


@needs_proj
def test_csv_positions_and_courses_are_projs(cli, played):
    d, result = played
    out = cli.run("export", d / "value.json", "--format", "csv", "--origin", origin_text())
    rows = list(csv.DictReader(io.StringIO(out.stdout)))
    assert len(rows) == len(result["trajectory"]["t"])
    to_enu = topocentric(ORIGIN)
    for row, (x, y) in zip(rows, result["trajectory"]["pursuer"]):
        assert float(row["x"]) == x and float(row["y"]) == y
        lon_p, lat_p, _ = to_enu.transform(x, y, 0.0, direction=TransformDirection.INVERSE)
        assert metres_apart(float(row["longitude"]), float(row["latitude"]), lon_p, lat_p) < 0.01
    moving = 0
    for a, b in zip(rows, rows[1:]):
        lon1, lat1, lon2, lat2 = (float(a["longitude"]), float(a["latitude"]),
                                  float(b["longitude"]), float(b["latitude"]))
        if metres_apart(lon1, lat1, lon2, lat2) < 1.0:
            continue  # (a step of a few centimetres has no azimuth worth comparing)
        azimuth = GEOD.inv(lon1, lat1, lon2, lat2)[0] % 360.0
        turn = (float(a["course"]) - azimuth + 180.0) % 360.0 - 180.0
        assert abs(turn) < 1e-3, (a, b, azimuth)
        moving += 1
    assert moving > 10


@needs_proj
def test_mission_waypoints_lie_on_the_path(cli, played):
    d, result = played
    out = cli.run("export", d / "value.json", "--format", "qgc", "--origin", origin_text(),
                  "--tolerance", "5", "--altitude", "120")
    plan = json.loads(out.stdout)
    assert plan["fileType"] == "Plan" and plan["mission"]["plannedHomePosition"] == list(ORIGIN)
    to_enu = topocentric(ORIGIN)
    path = result["trajectory"]["pursuer"]
    on_earth = [to_enu.transform(x, y, 0.0, direction=TransformDirection.INVERSE)[:2]
                for x, y in path]
    waypoints = [i for i in plan["mission"]["items"] if i["command"] == 16]
    assert 2 <= len(waypoints) <= len(path)
    # Each waypoint is a sample of the path, placed where PROJ places it; the first and the last
    # are the path's ends.
    kept = []
    for w in waypoints:
        lat, lon, alt = w["params"][4:7]
        assert alt == 120 and w["params"][1] == 5
        gaps = [metres_apart(lon, lat, lon_p, lat_p) for lon_p, lat_p in on_earth]
        k = min(range(len(gaps)), key=gaps.__getitem__)
        assert gaps[k] < 0.01, w
        kept.append(k)
    assert kept[0] == 0 and kept[-1] == len(path) - 1 and kept == sorted(kept)
    local = [path[k] for k in kept]

    def to_legs(p):
        best = math.inf
        for (ax, ay), (bx, by) in zip(local, local[1:]):
            dx, dy = bx - ax, by - ay
            s = 0.0 if dx == dy == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy)
                                                      / (dx * dx + dy * dy)))
            best = min(best, math.hypot(p[0] - ax - s * dx, p[1] - ay - s * dy))
        return best

    assert max(to_legs(p) for p in path) <= 5.01


def test_bad_exports_name_the_field_and_write_nothing(cli, played, tmp_path):
    d, _ = played
    target = tmp_path / "out.geojson"
    cases = [
        (["--format", "kml"], "--format = kml"),
        (["--format", "geojson"], "--origin = missing"),
        (["--format", "qgc", "--origin", "95,10"], "--origin latitude = 95"),
        (["--format", "qgc", "--origin", "45,190"], "--origin longitude = 190"),
        (["--format", "csv", "--altitude", "50"], "--altitude = 50"),
        (["--format", "geojson", "--origin", "45,10", "--evaders"], "--evaders = true"),
        (["--format", "qgc", "--origin", "45,10", "--tolerance", "0"], "--tolerance = 0"),
        (["--format", "csv", "--origin", "45"], "--origin = 45"),
        (["--format", "csv", "--origin", ""], '--origin = ""'),
        (["--format", "geojson", "--origin", "90,10"], "--origin latitude = 90"),
        (["--format", "geojson", "--origin", "0,179.9999"], "--origin = 0,179.9999"),
    ]
    for args, message in cases:
        line = cli.error("export", d / "value.json", *args, "--out", target)
        assert line.startswith(message), (args, line)
        assert not target.exists()
    # A document whose kind is no string is refused as such, not with an internal error.
    (tmp_path / "odd.json").write_text('{"format": "sentinel/2", "kind": 5}')
    line = cli.error("export", tmp_path / "odd.json", "--format", "csv", "--out", target)
    assert line.startswith(f"result {tmp_path / 'odd.json'}: kind = 5"), line
    # A map has no path to export.
    cli.run("map", "--grid", "3", "--json", "--out", tmp_path / "map.json")
    line = cli.error("export", tmp_path / "map.json", "--format", "csv", "--out", target)
    assert line.startswith(f"result = {tmp_path / 'map.json'}: is a map"), line
    assert not target.exists()


def test_python_export_writes_what_the_cli_writes(cli, played, tmp_path):
    d, _ = played
    result = sentinel.Result.load(d / "value.json")
    for fmt, extra in [("csv", {}), ("geojson", {}), ("qgc", {"tolerance": 5, "altitude": 80})]:
        path = tmp_path / f"python.{fmt}"
        result.export(path, fmt, origin=ORIGIN, **extra)
        cli_args = [f"--{k}={v}" for k, v in extra.items()]
        expected = cli.run("export", d / "value.json", "--format", fmt, "--origin",
                           origin_text(), *cli_args).stdout
        assert path.read_text() == expected, fmt
    with pytest.raises(sentinel.InputError, match="^origin latitude = 95"):
        result.export(tmp_path / "x.geojson", "geojson", origin=(95, 10))
    with pytest.raises(sentinel.InputError, match="^origin = missing"):
        result.export(tmp_path / "x.geojson", "geojson")
    with pytest.raises(sentinel.InputError, match="^evaders = true"):
        result.export(tmp_path / "x.geojson", "geojson", origin=(45, 10), evaders=True)
    assert not (tmp_path / "x.geojson").exists()
