# SPDX-License-Identifier: BSD-3-Clause
# The Python module `glidetrack` (pybind11, numpy), for the system Python 3 (/usr/bin/python3 on
# Debian 12). It is a package folder: glidetrack/__init__.py, _api.py, the extension _glidetrack
# and its type stubs (__init__.pyi, py.typed).
#   build tree: <build>/python/glidetrack/      (PYTHONPATH=<build>/python)
#   install:    <prefix>/lib/python3.<minor>/dist-packages/glidetrack/
# /usr/bin/python3 searches lib/python3.<minor>/dist-packages under /usr and /usr/local; for any
# other prefix, PYTHONPATH names that folder. The module finds config/ at
# <prefix>/share/glidetrack (or $GLIDETRACK_DATA_DIR), as the CLI does.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
set(GLIDETRACK_PYTHON_COMPONENTS Interpreter Development.Module)
if(GLIDETRACK_BUILD_BENCHMARKS)
  list(APPEND GLIDETRACK_PYTHON_COMPONENTS Development.Embed)  # the benchmark embeds the interpreter
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS ${GLIDETRACK_PYTHON_COMPONENTS})
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

file(GLOB GLIDETRACK_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(glidetrack_python MODULE ${GLIDETRACK_PY_SOURCES})
set(GLIDETRACK_PY_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/glidetrack)
set_target_properties(glidetrack_python PROPERTIES OUTPUT_NAME _glidetrack
  LIBRARY_OUTPUT_DIRECTORY ${GLIDETRACK_PY_PACKAGE_DIR})
target_link_libraries(glidetrack_python PRIVATE glidetrack::glidetrack)
target_compile_options(glidetrack_python PRIVATE ${GLIDETRACK_WARNINGS})
# The package's Python files, copied next to the extension at every build.
file(GLOB GLIDETRACK_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glidetrack/*.py)
foreach(f ${GLIDETRACK_PY_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(TARGET glidetrack_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${GLIDETRACK_PY_PACKAGE_DIR}/${name})
endforeach()
# Then the type stubs, __init__.pyi and py.typed, written from the module just built, so they
# list what it holds (tests/python/test_api_behaviour.py checks them against it).
set(GLIDETRACK_PY_STUBS ${GLIDETRACK_PY_PACKAGE_DIR}/__init__.pyi ${GLIDETRACK_PY_PACKAGE_DIR}/py.typed)
add_custom_command(TARGET glidetrack_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py ${PROJECT_BINARY_DIR}/python
  BYPRODUCTS ${GLIDETRACK_PY_STUBS}
  COMMENT "Writing the type stubs of the glidetrack module")

set(GLIDETRACK_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
  CACHE STRING "Where the Python package is installed, relative to the prefix")
install(TARGETS glidetrack_python LIBRARY DESTINATION ${GLIDETRACK_PYTHON_INSTALL_DIR}/glidetrack COMPONENT python)
install(FILES ${GLIDETRACK_PY_FILES} ${GLIDETRACK_PY_STUBS} DESTINATION ${GLIDETRACK_PYTHON_INSTALL_DIR}/glidetrack COMPONENT python)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/python/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples/python
  COMPONENT python FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)

if(GLIDETRACK_BUILD_TESTS)
  # The pytest suite (tests/python), which also runs the tutorial scripts of examples/python.
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GLIDETRACK_CLI=$<TARGET_FILE:glidetrack_cli>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  add_dependencies(glidetrack_python glidetrack_cli)
endif()

if(GLIDETRACK_BUILD_BENCHMARKS)
  # The cost of a Python controller in the loop (Google Benchmark with an embedded interpreter).
  add_executable(glidetrack_bench_python ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_python_controller.cpp)
  target_link_libraries(glidetrack_bench_python PRIVATE pybind11::embed Python3::Python benchmark::benchmark)
  target_compile_definitions(glidetrack_bench_python PRIVATE GLIDETRACK_PYTHON_PATH="${PROJECT_BINARY_DIR}/python")
  add_dependencies(glidetrack_bench_python glidetrack_python)
endif()
