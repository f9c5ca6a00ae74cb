# The Python module (docs/python.md): `_sentinel`, the pybind11 bindings, and `sentinel.py`,
# the package users import, both placed at the build tree's root beside the tool, so that
# `cd build && python3 -c "import sentinel"` works after the README's build.
#
# Debian's interpreter, whose NumPy, pytest and matplotlib scripts/install-deps installs, is
# preferred to another python3 earlier on PATH (pyenv's, say) that lacks them.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)
message(STATUS "Sentinel: Python module for ${Python_EXECUTABLE} (${Python_VERSION})")

# NO_EXTRAS: no link-time optimisation of the bindings (it doubled their link time; the work
# is in the libraries, already at -O3).
pybind11_add_module(_sentinel MODULE NO_EXTRAS module.cpp scenario_bindings.cpp
  result_bindings.cpp method_bindings.cpp)
# Only what the bindings call: not the command-line glue, CLI11 or MPI.
target_link_libraries(_sentinel PRIVATE sentinel_feasibility sentinel_plot sentinel_export sentinel_optimal_control
  sentinel_closed_loop)
target_compile_options(_sentinel PRIVATE ${SENTINEL_GLUE_OPTIONS})
# One translation unit per file: four pybind11 files compile in parallel on 2 cores.
set_target_properties(_sentinel PROPERTIES UNITY_BUILD OFF
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/sentinel.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/sentinel.py
    ${PROJECT_BINARY_DIR}/sentinel.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sentinel.py)
add_custom_target(sentinel_python ALL DEPENDS ${PROJECT_BINARY_DIR}/sentinel.py _sentinel)

# Installed into lib/python3.X/dist-packages under the prefix (site-packages where the
# interpreter is not Debian's): with the default prefix /usr/local, Debian's python3 finds it.
if(NOT DEFINED SENTINEL_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -c
    "import sys; print('dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages')"
    OUTPUT_VARIABLE _packages OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(SENTINEL_PYTHON_INSTALL_DIR
    lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${_packages})
endif()
install(TARGETS _sentinel LIBRARY DESTINATION ${SENTINEL_PYTHON_INSTALL_DIR})
install(FILES sentinel.py DESTINATION ${SENTINEL_PYTHON_INSTALL_DIR})
set(SENTINEL_PYTHON_INSTALL_DIR ${SENTINEL_PYTHON_INSTALL_DIR} PARENT_SCOPE)
# The interpreter the tests run the module with (tests/python).
set(SENTINEL_PYTHON ${Python_EXECUTABLE} CACHE INTERNAL "Python interpreter of the module")
