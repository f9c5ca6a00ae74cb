"""plan(progress=f): what f receives and when, what its answers and exceptions do; Ctrl-C; and
the GIL released while the library computes (docs/python.md "Progress and cancelling")."""

import os
import signal
import subprocess
import sys
import threading
import time

import pytest

from conftest import sentinel


class Custom(Exception):
    pass


def test_custom_exception_propagates_unchanged():
    raised = Custom("from the callback")

    def cb(p):
        if p.nodes > 50:
            raise raised

    with pytest.raises(Custom) as info:
        sentinel.plan(nodes=5000, progress=cb)
    assert info.value is raised


def test_exception_stops_the_run_at_once():
    calls = []

    def cb(p):
        calls.append(p)
        raise Custom()

    t = time.monotonic()
    with pytest.raises(Custom):
        sentinel.plan(time_budget=20, progress=cb)
    assert time.monotonic() - t < 5
    assert len(calls) == 1


def test_keyboard_interrupt_from_callback_propagates():
    def cb(p):
        raise KeyboardInterrupt

    t = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        sentinel.plan(time_budget=20, progress=cb)
    assert time.monotonic() - t < 5


def test_returning_false_cancels_with_the_plan_so_far():
    seen = []

    def cb(p):
        seen.append(p)
        return False if p.nodes >= 30 else None

    r = sentinel.plan(nodes=5000, progress=cb)
    assert isinstance(r, sentinel.Result) and r.kind == "plan"
    assert r["stats"]["termination"] == "cancelled"
    assert 30 <= r["stats"]["nodes"] < 5000
    assert r.trajectory is not None and r.value is not None
    # the plan is a plan of the tree grown so far: reproduced by its node count
    again = sentinel.plan(nodes=r["stats"]["nodes"])
    assert again.value == r.value


def test_returning_false_at_once():
    r = sentinel.plan(nodes=5000, progress=lambda p: False)
    assert r["stats"]["termination"] == "cancelled"
    assert r["stats"]["nodes"] < 5000


def test_returning_false_stops_a_timed_run_early():
    start = time.monotonic()

    def cb(p):
        return time.monotonic() - start < 0.3

    r = sentinel.plan(time_budget=20, progress=cb)
    assert time.monotonic() - start < 5
    assert r["stats"]["termination"] == "cancelled"


def test_returning_other_falsy_values_does_not_cancel():
    for answer in (None, 0, "", True):
        r = sentinel.plan(nodes=300, progress=lambda p, a=answer: a)
        assert r["stats"]["nodes"] == 300, answer
        assert r["stats"]["termination"] != "cancelled"


def test_callback_receives_progress_with_increasing_nodes():
    seen = []
    r = sentinel.plan(nodes=800, progress=seen.append)
    assert seen
    for p in seen:
        assert isinstance(p, sentinel.Progress)
        assert isinstance(p.nodes, int) and isinstance(p.seconds, float)
        assert isinstance(p.value, sentinel.Outcome)
        assert isinstance(p.improved, bool)
        assert 1 <= p.nodes <= 800
    nodes = [p.nodes for p in seen]
    assert nodes == sorted(nodes)
    assert nodes[-1] > nodes[0]
    secs = [p.seconds for p in seen]
    assert secs == sorted(secs)
    # each improvement is one the document records (nodes and value)
    recorded = {(q["nodes"], q["escapes"], q["distance"]) for q in r["progress"]}
    for p in seen:
        if p.improved:
            assert (p.nodes, p.value.escapes, p.value.distance) in recorded
    # the progress callback does not change the plan
    assert sentinel.plan(nodes=800).to_json().split('"progress"')[0] == \
        r.to_json().split('"progress"')[0]


def test_reports_every_tenth_of_a_second():
    seen = []
    sentinel.plan(time_budget=0.6, progress=seen.append)
    periodic = [p for p in seen if not p.improved]
    assert len(periodic) >= 2
    times = [p.seconds for p in seen]
    gaps = [b - a for a, b in zip(times, times[1:])]
    assert max(gaps) < 0.35


def test_improved_reports_are_improvements():
    # docs/python.md: f is called "at each improvement of the best value"; a report with
    # improved=True must carry a better value than the previous improvement's.
    seen = []
    sentinel.plan(time_budget=0.3, progress=seen.append)
    improved = [p for p in seen if p.improved]
    for a, b in zip(improved, improved[1:]):
        assert b.value.better_than(a.value), (a, b)


@pytest.mark.parametrize("threads", [1, 2])
def test_callback_runs_on_the_calling_thread(threads):
    ids = set()
    sentinel.plan(nodes=1500, threads=threads, progress=lambda p: ids.add(threading.get_ident()))
    assert ids == {threading.get_ident()}

    # and from a thread of its own
    box = {}

    def worker():
        box["ids"] = set()
        sentinel.plan(nodes=800, threads=threads,
                      progress=lambda p: box["ids"].add(threading.get_ident()))
        box["me"] = threading.get_ident()

    t = threading.Thread(target=worker)
    t.start()
    t.join(30)
    assert box["ids"] == {box["me"]}


def test_exception_in_a_worker_thread_propagates_there():
    box = {}

    def worker():
        try:
            sentinel.plan(nodes=5000, progress=lambda p: (_ for _ in ()).throw(Custom()))
        except Custom:
            box["ok"] = True

    t = threading.Thread(target=worker)
    t.start()
    t.join(30)
    assert box.get("ok")


# --------------------------------------------------------------------------- Ctrl-C (SIGINT)

SIGINT_SCRIPT = """
import sys, time
import sentinel
print("STARTED", flush=True)
t = time.monotonic()
try:
    sentinel.plan(time_budget=30{extra})
except KeyboardInterrupt:
    print("INTERRUPTED", round(time.monotonic() - t, 2), flush=True)
    r = sentinel.plan(nodes=50)            # the module still works
    print("RECOVERED", r["stats"]["nodes"], flush=True)
    sys.exit(0)
print("NOT INTERRUPTED", flush=True)
sys.exit(3)
"""


@pytest.mark.parametrize("extra", ["", ", threads=2", ", progress=lambda p: None"])
def test_sigint_stops_a_long_plan_quickly(extra, tmp_path):
    env = dict(os.environ)
    paths = [os.path.dirname(os.path.abspath(sentinel.__file__))]
    paths += [os.path.abspath(p) for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
    env["PYTHONPATH"] = os.pathsep.join(paths)
    proc = subprocess.Popen([sys.executable, "-c", SIGINT_SCRIPT.format(extra=extra)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                            cwd=tmp_path)
    try:
        assert proc.stdout.readline().strip() == "STARTED"
        time.sleep(0.7)  # well inside plan()
        sent = time.monotonic()
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=10)
        took = time.monotonic() - sent
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, (proc.returncode, out, err)
    assert "INTERRUPTED" in out and "RECOVERED 50" in out
    assert took < 5, f"took {took:.1f} s to stop after SIGINT"


# ------------------------------------------------------------------------------ the GIL

def _count_while(run):
    """How far a Python thread counts while `run()` runs in this one, and how long it ran."""
    counter = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counter[0] += 1

    t = threading.Thread(target=count)
    t.start()
    try:
        time.sleep(0.05)
        before = counter[0]
        start = time.monotonic()
        run()
        took = time.monotonic() - start
        during = counter[0] - before
    finally:
        stop.set()
        t.join()
    return during, took


def _baseline_rate():
    during, took = _count_while(lambda: time.sleep(0.3))
    return during / took


def test_the_gil_is_released_while_planning():
    rate = _baseline_rate()
    during, took = _count_while(lambda: sentinel.plan(nodes=1500, threads=1))
    assert took > 0.1, "plan too quick to measure"
    # with the GIL held the counter would only move at the 0.1 s reports
    assert during > 0.2 * rate * took, (during, rate, took)


def test_the_gil_is_released_while_planning_with_a_callback():
    rate = _baseline_rate()
    during, took = _count_while(lambda: sentinel.plan(nodes=1500, threads=1,
                                                      progress=lambda p: None))
    assert during > 0.2 * rate * took, (during, rate, took)


def test_the_gil_is_released_while_optimizing():
    rate = _baseline_rate()
    during, took = _count_while(lambda: sentinel.optimize(nodes=40, intervals=5,
                                                          max_refinements=1))
    assert took > 0.1
    assert during > 0.2 * rate * took, (during, rate, took)


def test_two_plans_in_two_threads_match_sequential():
    results = {}

    def worker(seed):
        results[seed] = sentinel.plan(nodes=400, seed=seed, threads=1)

    threads = [threading.Thread(target=worker, args=(s,)) for s in (1, 2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    for seed in (1, 2):
        alone = sentinel.plan(nodes=400, seed=seed, threads=1)
        assert results[seed].waypoints.tolist() == alone.waypoints.tolist()
        assert results[seed].value == alone.value


def test_the_gil_measure_sees_a_held_gil():
    # guards the GIL tests: C code that keeps the GIL (list.sort of floats) stops the counter
    import random
    rate = _baseline_rate()
    big = [random.random() for _ in range(1_200_000)]
    during, took = _count_while(lambda: sorted(big))
    assert took > 0.1
    assert during < 0.2 * rate * took, (during, rate, took)


def test_the_gil_is_released_while_running_trials_and_maps():
    from conftest import SCENARIOS
    rate = _baseline_rate()
    during, took = _count_while(lambda: sentinel.run(SCENARIOS / "thesis-fig6.12.yaml",
                                                     trials=4, threads=1))
    assert took > 0.1
    assert during > 0.2 * rate * took, ("run", during, rate, took)
    during, took = _count_while(lambda: sentinel.map(grid=(4, 4), method="plan", nodes=150,
                                                     threads=1))
    assert took > 0.1
    assert during > 0.2 * rate * took, ("map", during, rate, took)
