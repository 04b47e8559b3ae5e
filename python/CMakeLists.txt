# The Python package `granwave` (python/granwave, docs/python.md). Installed where Debian's
# /usr/bin/python3 looks under the prefix (lib/python3.X/dist-packages: on its path for
# the prefixes /usr and /usr/local; elsewhere set PYTHONPATH), and linked into the build
# tree as build/python/granwave, where build/bin/granwave-plot looks for it.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  set(_granwave_python_dir "lib/python3.${Python3_VERSION_MINOR}/dist-packages")
else()
  set(_granwave_python_dir "lib/python3/dist-packages")
endif()
set(GRANWAVE_PYTHON_INSTALL_DIR "${_granwave_python_dir}" CACHE STRING
    "where `cmake --install` puts the granwave Python package, relative to the prefix")
install(DIRECTORY granwave DESTINATION ${GRANWAVE_PYTHON_INSTALL_DIR}
        PATTERN __pycache__ EXCLUDE)

file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/python)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/granwave ${PROJECT_BINARY_DIR}/python/granwave SYMBOLIC)
