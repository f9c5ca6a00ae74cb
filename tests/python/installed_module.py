"""The module as installed by `cmake --install build --prefix PREFIX` (CTest: Package.python):
it must import from PREFIX, not from the build tree, and compute."""
import os
import sys

import sentinel
import _sentinel

prefix = os.path.realpath(sys.argv[1])
for module in (sentinel, _sentinel):
    where = os.path.realpath(module.__file__)
    if not where.startswith(prefix + os.sep):
        sys.exit(f"{module.__name__} imported from {where}, not from the prefix {prefix}")
result = sentinel.value()
if result.value.escapes != 0 or not result.captures:
    sys.exit(f"unexpected value of the built-in scenario: {result}")
print("installed module:", os.path.realpath(sentinel.__file__), result)
