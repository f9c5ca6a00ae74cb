"""Result.figure draws what `sentinel plot` draws (PNG, SVG, PDF by extension); html writes the
viewer; a bad extension or kind is an InputError; sentinel.draw works under matplotlib's Agg
backend."""

import re

import pytest

from conftest import SCENARIOS, sentinel

PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def plan_and_file(cli, tmp_path_factory):
    d = tmp_path_factory.mktemp("fig")
    path = d / "plan.json"
    cli.run("plan", "--nodes", 150, "--seed", 2, "--tree", "--snapshots", "50,150", "--json",
            "--out", path)
    return sentinel.Result.load(path), path


@pytest.mark.parametrize("ext,magic", [("png", PNG), ("svg", None), ("pdf", b"%PDF")])
def test_figure_writes_the_format(plan_and_file, tmp_path, ext, magic):
    r, _ = plan_and_file
    out = tmp_path / f"plan.{ext}"
    r.figure(out)
    data = out.read_bytes()
    assert len(data) > 1000
    if magic:
        assert data.startswith(magic)
    else:
        head = data[:400].decode("utf-8", "replace")
        assert "<svg" in head or head.startswith("<?xml")


def test_png_is_the_clis_bytes(cli, plan_and_file, tmp_path):
    r, path = plan_and_file
    for kind in ("plan", "tree", "progression", "convergence"):
        theirs = tmp_path / f"cli-{kind}.png"
        cli.run("plot", path, "-o", theirs, "--kind", kind)
        mine = tmp_path / f"mine-{kind}.png"
        r.figure(str(mine), kind=kind)
        assert mine.read_bytes() == theirs.read_bytes(), kind


def test_png_size_and_default_kind_are_the_clis(cli, plan_and_file, tmp_path):
    r, path = plan_and_file
    theirs = tmp_path / "cli.png"
    cli.run("plot", path, "-o", theirs, "--width", 320, "--height", 240)
    mine = tmp_path / "mine.png"
    r.figure(mine, width=320, height=240)
    assert mine.read_bytes() == theirs.read_bytes()
    data = mine.read_bytes()
    assert int.from_bytes(data[16:20], "big") == 320
    assert int.from_bytes(data[20:24], "big") == 240


def test_svg_is_the_clis_modulo_surface_ids(cli, plan_and_file, tmp_path):
    r, path = plan_and_file
    theirs = tmp_path / "cli.svg"
    cli.run("plot", path, "-o", theirs)
    mine = tmp_path / "mine.svg"
    r.figure(mine)
    norm = lambda t: re.sub(r"surface\d+", "surface", t)  # noqa: E731 - cairo's counters
    assert norm(mine.read_text()) == norm(theirs.read_text())


def test_comparison_figure(cli, tmp_path):
    a_path, b_path = tmp_path / "a.json", tmp_path / "b.json"
    cli.run("plan", "--nodes", 100, "--json", "--out", a_path)
    cli.run("simulate", "--waypoints", a_path, "--order", "0,1", "--json",
            "--out", b_path)
    theirs = tmp_path / "cli.png"
    cli.run("plot", a_path, "--compare", b_path, "-o", theirs)
    mine = tmp_path / "mine.png"
    sentinel.Result.load(a_path).figure(mine, kind="comparison",
                                        compare=sentinel.Result.load(b_path))
    assert mine.read_bytes() == theirs.read_bytes()


@pytest.mark.parametrize("kind", ["map", "run"])
def test_figures_of_maps_and_runs(cli, tmp_path, kind):
    r = sentinel.map(grid=(5, 3)) if kind == "map" else sentinel.run(nodes=40)
    out = tmp_path / f"{kind}.png"
    r.figure(out)
    assert out.read_bytes().startswith(PNG)


def test_bad_extension_is_an_input_error(plan_and_file, tmp_path):
    r, _ = plan_and_file
    for name in ("plan.bmp", "plan", "plan.PNG.txt"):
        with pytest.raises(sentinel.InputError) as e:
            r.figure(tmp_path / name)
        assert e.value.field == "path"
        assert not (tmp_path / name).exists()


def test_bad_kind_is_an_input_error(plan_and_file, tmp_path):
    r, _ = plan_and_file
    with pytest.raises(sentinel.InputError) as e:
        r.figure(tmp_path / "x.png", kind="bogus")
    assert e.value.field == "kind"
    with pytest.raises(sentinel.InputError):
        sentinel.value().figure(tmp_path / "x.png", kind="tree")  # a value has no tree


def test_html_is_the_clis(cli, plan_and_file, tmp_path):
    r, path = plan_and_file
    theirs = tmp_path / "cli.html"
    cli.run("plot", path, "--html", theirs)
    mine = tmp_path / "mine.html"
    r.html(mine)
    assert mine.read_bytes() == theirs.read_bytes()
    assert b"<html" in mine.read_bytes()[:2000].lower()


def test_draw_with_agg(tmp_path):
    mpl = pytest.importorskip("matplotlib")
    mpl.use("Agg")
    import matplotlib.pyplot as plt

    r = sentinel.plan(SCENARIOS / "thesis-fig6.10.yaml", nodes=120)
    ax = sentinel.draw(r)
    assert ax is not None
    # a line for the pursuer and one per evader
    assert len(ax.get_lines()) >= 1 + r.scenario.evader_count
    xs = ax.get_lines()[0].get_xdata()
    assert list(xs) == r.trajectory.pursuer[:, 0].tolist()
    out = tmp_path / "draw.png"
    ax.figure.savefig(out)
    assert out.read_bytes().startswith(PNG)
    # a second result dashed over the first, on the given axes
    fig, ax2 = plt.subplots()
    sentinel.draw(r, ax=ax2)
    before = len(ax2.get_lines())
    same = sentinel.draw(sentinel.simulate(None, r), ax=ax2, linestyle="--")
    assert same is ax2
    assert len(ax2.get_lines()) > before
    assert all(line.get_linestyle() == "--" for line in ax2.get_lines()[before:]
               if line.get_marker() in ("None", "", None))
    assert all(line.get_linestyle() == "-" for line in ax2.get_lines()[:before]
               if line.get_marker() in ("None", "", None))
    plt.close("all")


def test_draw_keeps_the_legend_off_the_arena_and_in_the_figure(tmp_path):
    mpl = pytest.importorskip("matplotlib")
    mpl.use("Agg")
    import matplotlib.patches as patches
    import matplotlib.pyplot as plt

    for r in (sentinel.plan(SCENARIOS / "thesis-fig6.10.yaml", nodes=120), sentinel.value()):
        ax = sentinel.draw(r)
        fig = ax.figure
        fig.savefig(tmp_path / "legend.png")  # lays the figure out
        renderer = fig.canvas.get_renderer()
        legend = ax.get_legend().get_window_extent(renderer)
        safe = next(p for p in ax.patches if isinstance(p, patches.Circle))
        arena = ax.get_window_extent(renderer)
        assert not legend.overlaps(safe.get_window_extent(renderer)), "legend over the safe house"
        assert not legend.overlaps(arena), "legend over the arena"
        page = fig.bbox
        assert page.x0 <= legend.x0 and legend.x1 <= page.x1, "legend cut off the figure"
        assert page.y0 <= legend.y0 and legend.y1 <= page.y1, "legend cut off the figure"
        plt.close(fig)


def test_draw_in_a_fresh_interpreter_with_mplbackend_agg(tmp_path):
    from conftest import run_python
    code = ("import sentinel, matplotlib\n"
            "assert matplotlib.get_backend().lower() == 'agg'\n"
            "ax = sentinel.draw(sentinel.value())\n"
            "ax.figure.savefig('v.png')\n"
            "print('DONE')\n")
    proc = run_python(code, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "v.png").read_bytes().startswith(PNG)
