# The Python module's tests (pytest, from Debian), one CTest test per file so that CTest runs
# them in parallel; the examples, each run as a user runs it; and the installed package: the
# module imported from an install prefix, and a C++ project built against it with
# find_package(Sentinel) (tests/package). docs/python.md.
set(SENTINEL_PYTHON_ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}"
  "SENTINEL_BINARY=$<TARGET_FILE:sentinel>"
  "SENTINEL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "MPLBACKEND=Agg")

file(GLOB SENTINEL_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${SENTINEL_PYTHON_TESTS})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME Python.${name}
    COMMAND ${SENTINEL_PYTHON} -m pytest -q -p no:cacheprovider ${file})
  set_tests_properties(Python.${name} PROPERTIES
    ENVIRONMENT "${SENTINEL_PYTHON_ENVIRONMENT}" TIMEOUT 600 LABELS python)
endforeach()

# `pip install .` into a venv, then the module used from elsewhere (docs/python.md "Installing
# with pip"): it builds the module's libraries once more, on two cores, in a few minutes.
add_test(NAME Python.pip_install
  COMMAND ${SENTINEL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pip_install.py ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/pip)
set_tests_properties(Python.pip_install PROPERTIES PROCESSORS 2 TIMEOUT 900 LABELS python
  ENVIRONMENT "CMAKE_BUILD_PARALLEL_LEVEL=2")

file(GLOB SENTINEL_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.py)
foreach(file ${SENTINEL_EXAMPLES})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME Python.examples.${name}
    COMMAND ${SENTINEL_PYTHON} ${file} ${CMAKE_CURRENT_BINARY_DIR}/examples/${name})
  set_tests_properties(Python.examples.${name} PROPERTIES
    ENVIRONMENT "${SENTINEL_PYTHON_ENVIRONMENT}" TIMEOUT 600 LABELS python)
endforeach()

# The package: installed into a fresh prefix, then used from there.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/package/prefix)
add_test(NAME Package.install
  COMMAND sh -c "rm -rf \"$1\" \"$2\" && \"$3\" --install \"$4\" --prefix \"$1\"" install
    ${prefix} ${CMAKE_CURRENT_BINARY_DIR}/package/consumer ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR})
set_tests_properties(Package.install PROPERTIES FIXTURES_SETUP SentinelInstalled)
add_test(NAME Package.find_package
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test ${PROJECT_SOURCE_DIR}/tests/package
      ${CMAKE_CURRENT_BINARY_DIR}/package/consumer
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    --test-command sentinel_consumer ${PROJECT_SOURCE_DIR}/docs/scenarios/thesis-fig5.3a.yaml)
set_tests_properties(Package.find_package PROPERTIES FIXTURES_REQUIRED SentinelInstalled
  TIMEOUT 600)
add_test(NAME Package.python
  COMMAND ${SENTINEL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/installed_module.py ${prefix})
set_tests_properties(Package.python PROPERTIES FIXTURES_REQUIRED SentinelInstalled
  ENVIRONMENT "PYTHONPATH=${prefix}/${SENTINEL_PYTHON_INSTALL_DIR}")
