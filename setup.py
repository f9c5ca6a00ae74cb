"""`pip install .`: builds the Python module with CMake (pyproject.toml says why setuptools).

Only the module's target, `_sentinel`, is built, with the libraries it links: not the tool, the
tests or the benchmarks. CMake builds in a temporary directory, and so does setuptools, so that
the source tree, whose `build/` is the README's CMake build tree, is left as it was.

Environment:
  SENTINEL_CMAKE_ARGS          extra CMake options (e.g. "-DCMAKE_CXX_COMPILER=clang++")
  CMAKE_BUILD_PARALLEL_LEVEL   build jobs (default: every core)
"""

import atexit
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
# setuptools' own build directories (build/lib.*, build/bdist.*, the egg-info) would land in
# the source tree, the first two inside the CMake build tree: they go here instead.
SCRATCH = Path(tempfile.mkdtemp(prefix="sentinel-pip-"))
atexit.register(shutil.rmtree, SCRATCH, ignore_errors=True)


def cmake_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(sentinel VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    """Configures the project with CMake and builds `_sentinel` for this interpreter."""

    def build_extension(self, ext):
        tree = SCRATCH / "cmake"
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(tree), "-DCMAKE_BUILD_TYPE=Release",
            # The interpreter pip runs, so that the module is built for it (a venv's python is
            # Debian's, with its headers and NumPy).
            f"-DPython_EXECUTABLE={sys.executable}",
            "-DSENTINEL_BUILD_TESTS=OFF", "-DSENTINEL_BUILD_BENCHMARKS=OFF",
            # The module links no MPI: not looking for it saves the configure step's time.
            "-DSENTINEL_USE_MPI=OFF",
            # As scripts/build: a one-off build of the libraries is quicker as a unity build.
            "-DCMAKE_UNITY_BUILD=ON", "-DCMAKE_UNITY_BUILD_BATCH_SIZE=6",
        ]
        if shutil.which("ninja"):
            configure += ["-G", "Ninja"]
        configure += shlex.split(os.environ.get("SENTINEL_CMAKE_ARGS", ""))
        subprocess.run(configure, check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        subprocess.run(["cmake", "--build", str(tree), "--target", "_sentinel", "-j", jobs],
                       check=True)
        built = sorted(tree.glob("_sentinel*.so"))
        if len(built) != 1:
            sys.exit(f"setup.py: expected one _sentinel*.so in {tree}, found {built}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    version=cmake_version(),
    package_dir={"": "python"},
    py_modules=["sentinel"],
    ext_modules=[Extension("_sentinel", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(SCRATCH / "setuptools")},
             "egg_info": {"egg_base": str(SCRATCH)}},
    zip_safe=False,
)
