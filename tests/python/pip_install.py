"""`pip install .` as docs/python.md says (CTest: Python.pip_install): a venv made from
Debian's python3 with --system-site-packages, `pip install --no-build-isolation --no-deps
SOURCE` into it, then `import sentinel` and a plan from a directory that is neither the source
nor the build tree; and the source tree left as it was.

Usage: pip_install.py SOURCE_DIR WORK_DIR (WORK_DIR is emptied first).
"""

import os
import subprocess
import sys
import time
from pathlib import Path

source = Path(sys.argv[1]).resolve()
work = Path(sys.argv[2]).resolve()
subprocess.run(["rm", "-rf", str(work)], check=True)
work.mkdir(parents=True)
# The venv must not see the build tree's module, nor anything else PYTHONPATH points to.
env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
env.setdefault("CMAKE_BUILD_PARALLEL_LEVEL", "2")
# The packaging is under test, not the optimiser: the libraries are compiled at -O0 (still
# NDEBUG, a Release build's asserts), which takes half the time of -O3 on the test's 2 cores.
# The module a user installs is built as setup.py says; its speed is the build tree's.
env.setdefault("SENTINEL_CMAKE_ARGS", "'-DCMAKE_CXX_FLAGS_RELEASE=-O0 -DNDEBUG'")


def source_state():
    """What pip could leave in the source tree: new files (git's untracked ones, when it is a
    clone; changes to tracked files, which pip cannot make, are someone editing meanwhile) and
    setuptools' usual droppings, which .gitignore's build*/ would hide from git."""
    state = []
    if (source / ".git").exists():
        status = subprocess.run(["git", "-C", str(source), "status", "--porcelain",
                                 "--untracked-files=all"],
                                capture_output=True, text=True, check=True).stdout
        state += [line for line in status.splitlines() if line.startswith("??")]
    for pattern in ("*.egg-info", "python/*.egg-info", "build/lib.*", "build/bdist.*",
                    "build/temp.*", "dist"):
        state += sorted(str(p) for p in source.glob(pattern))
    return state


before = source_state()
venv = work / "venv"
subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True,
               env=env)
python = venv / "bin" / "python"
start = time.monotonic()
# As docs/python.md, plus --no-index: nothing can be downloaded, so nothing need be; and
# --no-cache-dir: the wheel is not kept in the user's ~/.cache.
subprocess.run([str(python), "-m", "pip", "install", "--no-build-isolation", "--no-deps",
                "--no-index", "--no-cache-dir", str(source)], check=True, env=env, cwd=work)
print(f"pip install: {time.monotonic() - start:.0f} s")

elsewhere = work / "elsewhere"
elsewhere.mkdir()
check = r"""
import importlib.metadata, os, sys
import sentinel, _sentinel
for module in (sentinel, _sentinel):
    where = os.path.realpath(module.__file__)
    assert where.startswith(os.path.realpath(sys.prefix) + os.sep), (module, where)
assert importlib.metadata.version("sentinel") == sentinel.__version__
plan = sentinel.plan(sentinel.Scenario(), nodes=60, seed=1)
assert plan.value.escapes == 0 and plan.trajectory.pursuer.shape[1] == 2, plan
print("installed:", os.path.realpath(sentinel.__file__), plan)
"""
subprocess.run([str(python), "-c", check], check=True, env=env, cwd=elsewhere)

after = source_state()
if after != before:
    sys.exit(f"pip install changed the source tree:\nbefore: {before}\nafter: {after}")
