"""Fixtures of the Python module's outside-in test suite (docs/python.md is the spec).

Environment:
  SENTINEL_BINARY      the CLI (default: <repo>/build/sentinel)
  SENTINEL_SOURCE_DIR  the repository root (default: two levels above this file)

The module itself is found on PYTHONPATH (the build tree). Every file a test writes goes under
pytest's tmp_path.
"""

import copy
import importlib
import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("SENTINEL_SOURCE_DIR",
                                 Path(__file__).resolve().parent.parent.parent)).resolve()
BINARY = Path(os.environ.get("SENTINEL_BINARY", SOURCE_DIR / "build" / "sentinel")).resolve()
SCENARIOS = SOURCE_DIR / "docs" / "scenarios"


def _import_sentinel():
    # The author may be rebuilding the module while the suite runs: retry for a little while.
    last = None
    for _ in range(30):
        try:
            return importlib.import_module("sentinel")
        except ImportError as e:  # pragma: no cover - only while a rebuild is under way
            last = e
            time.sleep(1)
    raise last


sentinel = _import_sentinel()


# --------------------------------------------------------------------------------------------
# The CLI
# --------------------------------------------------------------------------------------------

class Cli:
    """Runs the `sentinel` tool."""

    def __init__(self, binary):
        self.binary = str(binary)

    def run(self, *args, check=True, timeout=120):
        proc = subprocess.run([self.binary, *map(str, args)], capture_output=True, text=True,
                              timeout=timeout)
        if check and proc.returncode != 0:
            raise AssertionError(f"sentinel {' '.join(map(str, args))} exited "
                                 f"{proc.returncode}: {proc.stderr}")
        return proc

    def json_text(self, *args):
        """The exact text `sentinel ARGS --json` prints (with its final newline)."""
        return self.run(*args, "--json").stdout

    def json(self, *args):
        return json.loads(self.json_text(*args))

    def error(self, *args):
        """The CLI's one-line error message for bad ARGS (exit status 2), without 'sentinel: '."""
        proc = self.run(*args, check=False)
        assert proc.returncode == 2, (args, proc.returncode, proc.stderr)
        line = proc.stderr.strip().splitlines()[-1]
        assert line.startswith("sentinel: "), line
        return line[len("sentinel: "):]


@pytest.fixture(scope="session")
def cli():
    assert BINARY.exists(), f"no CLI at {BINARY} (set SENTINEL_BINARY)"
    return Cli(BINARY)


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def scenarios_dir():
    return SCENARIOS


# --------------------------------------------------------------------------------------------
# Comparing documents modulo wall-clock fields
# --------------------------------------------------------------------------------------------

# Keys that hold wall-clock time in every kind of result (docs/json.md): plan stats.seconds,
# progress[*].seconds, snapshots' stats.seconds, optimization.seconds, optimization.plan.seconds,
# optimization.solves[*].seconds, run replans[*].seconds, map.seconds. A run's top-level
# "seconds" is *game* time and is kept (keep_top_seconds=True).
def strip_timing(doc, keep_top_seconds=False):
    def walk(o, top):
        if isinstance(o, dict):
            return {k: walk(v, False) for k, v in o.items()
                    if not (k == "seconds" and not (top and keep_top_seconds))}
        if isinstance(o, list):
            return [walk(v, False) for v in o]
        return o
    return walk(copy.deepcopy(doc), True)


_SECONDS = re.compile(r'"seconds":(-?[0-9][0-9.eE+-]*)')


def mask_seconds_text(text):
    """The JSON text with every "seconds" number replaced by 0 (for byte comparisons)."""
    return _SECONDS.sub('"seconds":0', text)


def first_difference(a, b, path=""):
    """A readable path to the first difference of two JSON values, or None."""
    if type(a) is not type(b):
        return f"{path}: {type(a).__name__} {a!r:.80} != {type(b).__name__} {b!r:.80}"
    if isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                return f"{path}.{k}: only in {'second' if k not in a else 'first'}"
            d = first_difference(a[k], b[k], f"{path}.{k}")
            if d:
                return d
        return None
    if isinstance(a, list):
        if len(a) != len(b):
            return f"{path}: length {len(a)} != {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            d = first_difference(x, y, f"{path}[{i}]")
            if d:
                return d
        return None
    return None if a == b else f"{path}: {a!r} != {b!r}"


def assert_same_document(module_doc, cli_doc, keep_top_seconds=False):
    a = strip_timing(module_doc, keep_top_seconds)
    b = strip_timing(cli_doc, keep_top_seconds)
    d = first_difference(a, b)
    assert d is None, f"module and CLI documents differ at {d}"
    assert a == b


@pytest.fixture(scope="session")
def same_document():
    return assert_same_document


# --------------------------------------------------------------------------------------------
# Scenarios
# --------------------------------------------------------------------------------------------

CLOSED_LOOP_SECTION = """
closed_loop:
  control_rate: 40
  motion_capture: {position_noise: 0.001, heading_noise: 0.003}
  replan: {rate: 0.5, nodes: 30}
  evader_policies: ["1=straight"]
"""


@pytest.fixture
def closed_loop_file(tmp_path):
    """The thesis Fig. 6.4 robot case with a closed_loop section (no file in docs/scenarios has
    one), written under tmp_path."""
    text = (SCENARIOS / "thesis-fig6.4.yaml").read_text() + CLOSED_LOOP_SECTION
    path = tmp_path / "closed-loop.yaml"
    path.write_text(text)
    return path


def run_python(code, timeout=60, env_extra=None, **kwargs):
    """Runs `code` in a fresh interpreter with this one's PYTHONPATH; returns the process."""
    env = dict(os.environ)
    # the directory this interpreter imported the module from, made absolute (the child may
    # run elsewhere), then whatever PYTHONPATH held
    paths = [str(Path(sentinel.__file__).resolve().parent)]
    paths += [str(Path(p).resolve()) for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
    env["PYTHONPATH"] = os.pathsep.join(paths)
    env["MPLBACKEND"] = "Agg"
    if env_extra:
        env.update(env_extra)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=timeout, env=env, **kwargs)
