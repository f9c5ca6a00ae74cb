#!/usr/bin/env python3
"""The layering test (docs/architecture.md): every include in the library's sources must be of
the module's own headers or of a module below it, as the modules' DEPENDS in src/CMakeLists.txt
declare them (written by CMake to build/layers.json).

    check_layers.py LAYERS_JSON SRC_DIR       # exit 1, listing each upward or sideways include
    check_layers.py --self-test               # plants an upward include and expects a failure

Rules, for every file of src/<module>/ (tests and test support excluded: a module's tests may
drive it through the layers above, as the simulator's tests fly whole paths):
  * `#include "sentinel/X.hpp"` must name a public header of the module itself or of one it
    depends on, directly or through the modules below;
  * `#include "<other>/x.hpp"` (another module's private header) is never allowed;
  * the declared dependencies must form no cycle, and every folder of src/ must be a module.
"""
import json
import pathlib
import re
import shutil
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
EXEMPT_FOLDERS = {"testing"}  # test support only


def is_test(path):
    return path.name.endswith("_test.cpp") or "test_support" in path.name


def closure(layers, module, seen=None):
    seen = set() if seen is None else seen
    for d in layers.get(module, []):
        if d not in seen:
            seen.add(d)
            closure(layers, d, seen)
    return seen


def find_cycle(layers):
    state = {}

    def visit(m, stack):
        state[m] = 1
        for d in layers.get(m, []):
            if state.get(d) == 1:
                return stack + [m, d]
            if d not in state:
                found = visit(d, stack + [m])
                if found:
                    return found
        state[m] = 2
        return None

    for m in layers:
        if m not in state:
            found = visit(m, [])
            if found:
                return found
    return None


def check(layers, src):
    problems = []
    cycle = find_cycle(layers)
    if cycle:
        problems.append("the declared dependencies form a cycle: " + " -> ".join(cycle))
    owner = {}
    for header in src.glob("*/include/sentinel/*.hpp"):
        owner[header.name] = header.parts[-4]
    folders = {p.name for p in src.iterdir() if p.is_dir()} - EXEMPT_FOLDERS
    for folder in sorted(folders - set(layers)):
        problems.append(f"src/{folder}/ is no module of src/CMakeLists.txt (sentinel_module)")
    for module in sorted(folders & set(layers)):
        allowed = {module} | closure(layers, module)
        for path in sorted((src / module).rglob("*.[ch]pp")):
            if is_test(path):
                continue
            for included in INCLUDE.findall(path.read_text(errors="replace")):
                where = f"{path.relative_to(src.parent)}: #include \"{included}\""
                parts = included.split("/")
                if parts[0] == "sentinel" and len(parts) == 2:
                    home = owner.get(parts[1])
                    if home is None:
                        problems.append(f"{where}: no module has this public header")
                    elif home not in allowed:
                        problems.append(f"{where}: {home} is not below {module} "
                                        f"(it may use {', '.join(sorted(allowed - {module})) or 'nothing'})")
                elif len(parts) == 2 and parts[0] in folders:
                    if parts[0] != module:
                        problems.append(f"{where}: a private header of {parts[0]}")
                elif len(parts) == 1:
                    if not (path.parent / included).exists():
                        problems.append(f"{where}: no such header beside it")
    return problems


def self_test():
    """The checker must catch an upward include, a sideways private one and a cycle."""
    root = pathlib.Path(tempfile.mkdtemp())
    try:
        for m, headers in {"low": ["low.hpp"], "high": ["high.hpp"], "side": ["side.hpp"]}.items():
            (root / m / "include" / "sentinel").mkdir(parents=True)
            for h in headers:
                (root / m / "include" / "sentinel" / h).write_text("#pragma once\n")
        (root / "side" / "private.hpp").write_text("#pragma once\n")
        (root / "high" / "high.cpp").write_text('#include "sentinel/low.hpp"\n#include "sentinel/high.hpp"\n')
        (root / "low" / "low_test.cpp").write_text('#include "sentinel/high.hpp"\n')  # tests exempt
        layers = {"low": [], "side": ["low"], "high": ["low"]}
        assert check(layers, root) == [], check(layers, root)
        (root / "low" / "low.cpp").write_text('#include "sentinel/high.hpp"\n')
        assert any("high is not below low" in p for p in check(layers, root))
        (root / "low" / "low.cpp").write_text('#include "side/private.hpp"\n')
        assert any("private header of side" in p for p in check(layers, root))
        (root / "low" / "low.cpp").unlink()
        assert any("cycle" in p for p in check({"low": ["high"], "high": ["low"], "side": []}, root))
    finally:
        shutil.rmtree(root)
    print("check_layers: self-test passed")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return 0
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    layers = json.loads(pathlib.Path(sys.argv[1]).read_text())
    problems = check(layers, pathlib.Path(sys.argv[2]))
    for p in problems:
        print("layering: " + p)
    if not problems:
        print(f"layering: {len(layers)} modules, every include goes down the layers")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
