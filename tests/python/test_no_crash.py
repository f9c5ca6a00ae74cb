"""No input crashes the interpreter (docs/python.md "Errors"). Each case runs in a fresh
interpreter, which must exit by itself (not by a signal) after printing DONE. Any Exception a
call raises is caught there (which exception each bad input should raise is test_errors.py's
business); a BaseException other than the ones a case expects (KeyboardInterrupt, SystemExit)
is reported."""

import signal
import textwrap

import pytest

from conftest import run_python

PRELUDE = """
import json, math, sys
import numpy as np
import sentinel
def expect(call, *types):
    try:
        call()
    except types:
        return
    except Exception:
        return
    except BaseException as e:
        print("UNEXPECTED", type(e).__name__, str(e)[:200]); sys.stdout.flush()
        return
BASE = dict(width=5, height=5, pursuer=(3.5, 2.5), pursuer_speed=1.5, evader_speed=1.0)
"""

CASES = {
    "callback raising": """
        class Boom(Exception): pass
        def cb(p): raise Boom("x")
        for _ in range(5):
            expect(lambda: sentinel.plan(nodes=3000, progress=cb), Boom)
        r = sentinel.plan(nodes=100)          # the module still works afterwards
        assert r["stats"]["nodes"] == 100
    """,
    "callback raising on a later call, with threads": """
        calls = [0]
        def cb(p):
            calls[0] += 1
            if calls[0] == 3: raise RuntimeError("third")
        expect(lambda: sentinel.plan(nodes=3000, threads=2, progress=cb), RuntimeError)
    """,
    "callback raising BaseException subclasses": """
        def cb(p): raise SystemExit(3)
        expect(lambda: sentinel.plan(nodes=3000, progress=cb), SystemExit)
        def cb2(p): raise KeyboardInterrupt
        expect(lambda: sentinel.plan(nodes=3000, progress=cb2), KeyboardInterrupt)
    """,
    "callback returning odd things": """
        for answer in (None, 0, "", [], np.bool_(False), object()):
            sentinel.plan(nodes=200, progress=lambda p, a=answer: a)
    """,
    "callback planning itself": """
        def cb(p):
            sentinel.value()
            sentinel.plan(nodes=20)
        sentinel.plan(nodes=500, progress=cb)
    """,
    "planner interrupted by a signal": """
        import signal, threading, os
        threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        expect(lambda: sentinel.plan(time_budget=10), KeyboardInterrupt)
        sentinel.plan(nodes=100)
    """,
    "garbage to from_json": """
        texts = ["", " ", "null", "[]", "{}", "3", '"x"', '{"format": "sentinel/1"}',
                 '{"format": "sentinel/1", "kind": 3}', "{" * 1000, "\\x00\\x01",
                 '{"format": "sentinel/1", "kind": "plan", "trajectory": 3}',
                 '{"format": "sentinel/1", "kind": "plan", "trajectory": {"t": [1], '
                 '"pursuer": [[1]], "evaders": []}}',
                 '{"format": "sentinel/1", "kind": "plan", "trajectory": {"t": [1, 2], '
                 '"pursuer": [[1, 1], [1, 2]], "evaders": [[[1, 1]]]}}']
        for t in texts:
            expect(lambda: sentinel.Result.from_json(t), sentinel.InputError)
        expect(lambda: sentinel.Result.from_json(b"\\xff\\xfe\\x00"), sentinel.InputError)
        for bad in (None, 3, [1, 2], {1: 2}, {"format": float("nan")}):
            expect(lambda: sentinel.Result.from_json(bad), sentinel.InputError, TypeError)
    """,
    "deeply nested JSON to from_json": """
        expect(lambda: sentinel.Result.from_json("[" * 100000 + "]" * 100000),
               sentinel.InputError)
    """,
    "captures and escapes with empty points": """
        # The library's reader refuses such a result whole, naming the member.
        expect(lambda: sentinel.Result.from_json({
            "format": "sentinel/1", "kind": "value",
            "captures": [{"evader": 0, "time": 1, "point": [], "distance": 1}],
            "escape_events": [{"evader": 0, "time": 1, "point": [], "reason": "x"}]}),
            sentinel.InputError)
    """,
    "garbage results to simulate, run, figure, html": """
        for d in ({"format": "sentinel/1", "kind": "plan", "waypoints": [[1]]},
                  {"format": "sentinel/1", "kind": "plan", "waypoints": [[1, 1]],
                   "legs": [{"waypoints": "x"}]},
                  {"format": "sentinel/1", "kind": "plan", "waypoints": [[1, 1]],
                   "order": [5, 5]},
                  {"format": "sentinel/1", "kind": "plan", "trajectory": {"t": [], "pursuer": [],
                   "evaders": []}}):
            # Refused as it is read (the library's one reader of results), or, when a
            # malformed part is only what a method needs, by that method.
            try:
                r = sentinel.Result.from_json(d)
            except sentinel.InputError:
                expect(lambda: sentinel.simulate(None, d), sentinel.InputError)
                expect(lambda: sentinel.run(plan=d), sentinel.InputError)
                continue
            expect(lambda: sentinel.simulate(None, r), sentinel.InputError)
            expect(lambda: sentinel.run(plan=r), sentinel.InputError)
            expect(lambda: r.figure("/dev/null/x.png"), sentinel.InputError)
            expect(lambda: r.html("/dev/null/x.html"), sentinel.InputError)
            r.to_json(); r.to_dict(); repr(r)
    """,
    "huge numbers": """
        big = [10 ** 400, 2 ** 64, -2 ** 63 - 1, 1e308, -1e308, float("inf"), float("nan")]
        E = (sentinel.InputError,)
        for x in big:
            expect(lambda: sentinel.plan(nodes=x), *E)
            expect(lambda: sentinel.plan(nodes=10, gamma=x), *E)
            expect(lambda: sentinel.plan(nodes=10, seed=x), *E)
            expect(lambda: sentinel.map(grid=x), *E)
            expect(lambda: sentinel.map(grid=3, vary={"k": (1.1, x)}), *E)
            expect(lambda: sentinel.simulate(None, [[x, 1]]), *E)
            expect(lambda: sentinel.simulate(None, [[1, 1]], order=[x, 0]), *E)
            expect(lambda: sentinel.Scenario(**BASE, evaders=[(0.5, x)]), *E)
            expect(lambda: sentinel.Scenario().replace(width=x), *E)
            expect(lambda: sentinel.run(trials=x), *E)
            expect(lambda: sentinel.run(latency=x), *E)
            expect(lambda: sentinel.optimize(intervals=x), *E)
            expect(lambda: sentinel.Result.from_json({"format": "sentinel/1", "kind": "value",
                                                      "x": x}), *E)
    """,
    "NaN in a scenario dict": """
        d = sentinel.Scenario().to_dict()
        for path in (("arena", "width"), ("pursuer", "speed"), ("evaders", "speed")):
            e = json.loads(json.dumps(d))
            e[path[0]][path[1]] = float("nan")
            expect(lambda: sentinel.Scenario(e), sentinel.InputError)
            expect(lambda: sentinel.value(e), sentinel.InputError)
            expect(lambda: sentinel.plan(e, nodes=10), sentinel.InputError)
        e = json.loads(json.dumps(d)); e["evaders"]["positions"][0] = [float("nan"), 1]
        expect(lambda: sentinel.Scenario(e), sentinel.InputError)
        expect(lambda: sentinel.Scenario(**BASE, evaders=np.array([[np.nan, 1.0]])),
               sentinel.InputError)
        expect(lambda: sentinel.Scenario.from_text("arena: {width: .nan, height: 5}"),
               sentinel.InputError)
    """,
    "NumPy arrays as inputs": """
        arrays = [np.array([[0.5, 1], [0.5, 4]]), np.array([[0.5, 1], [0.5, 4]], np.float32),
                  np.array([[1, 1], [1, 4]]), np.array([[1, 0.5], [4, 0.5]])[:, ::-1],
                  np.zeros((0, 2)), np.zeros((2, 2, 2)), np.zeros(3), np.array(["a", "b"]),
                  np.array([[0.5, 1]], dtype=object), np.ma.masked_array([[0.5, 1]])]
        for a in arrays:
            expect(lambda: sentinel.Scenario(**BASE, evaders=a), sentinel.InputError)
            expect(lambda: sentinel.simulate(None, a), sentinel.InputError)
            expect(lambda: sentinel.run(sentinel.Scenario.robot().replace(evaders=a)),
                   sentinel.InputError)
        expect(lambda: sentinel.plan(nodes=np.array(50)), sentinel.InputError)
        expect(lambda: sentinel.plan(nodes=np.array([50])), sentinel.InputError)
        expect(lambda: sentinel.plan(nodes=100, snapshots=np.array([20, 50])), sentinel.InputError)
        expect(lambda: sentinel.simulate(None, [[1, 1]], order=np.array([1, 0])),
               sentinel.InputError)
        expect(lambda: sentinel.map(grid=np.int32(3)), sentinel.InputError)
        expect(lambda: sentinel.map(grid=(np.int64(3), np.int8(2))), sentinel.InputError)
    """,
    "results kept after the module's objects go": """
        import gc
        arrays = []
        for _ in range(20):
            r = sentinel.plan(nodes=80)
            arrays.append(r.trajectory.evaders)
            del r
        gc.collect()
        total = sum(float(a.sum()) for a in arrays)
        assert math.isfinite(total)
    """,
    "figure into a missing directory": """
        r = sentinel.value()
        for name in ("/nonexistent-dir/x.png", "/nonexistent-dir/x.svg", "/nonexistent-dir/x.pdf"):
            expect(lambda: r.figure(name), sentinel.InputError, OSError)
        expect(lambda: r.save("/nonexistent-dir/x.json"), sentinel.InputError, OSError)
        expect(lambda: r.html("/nonexistent-dir/x.html"), sentinel.InputError, OSError)
        expect(lambda: r.figure("x.png", width=-5), sentinel.InputError, TypeError)
        expect(lambda: r.figure("x.png", width=10 ** 9, height=10 ** 9), sentinel.InputError,
               TypeError, OverflowError, MemoryError)
    """,
}


@pytest.mark.parametrize("name", list(CASES))
def test_no_crash(name, tmp_path):
    code = PRELUDE + textwrap.dedent(CASES[name]) + "\nprint('DONE')\n"
    proc = run_python(code, timeout=60, cwd=tmp_path)
    if proc.returncode < 0:
        pytest.fail(f"the interpreter died of signal {signal.Signals(-proc.returncode).name}: "
                    f"{proc.stderr[-1500:]}")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "DONE" in proc.stdout
    unexpected = [line for line in proc.stdout.splitlines() if line.startswith("UNEXPECTED")]
    assert not unexpected, unexpected
