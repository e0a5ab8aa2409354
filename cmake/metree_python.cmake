# METREE_BUILD_PYTHON (docs/python.md): the Python module `metree`, built from pybind11 (Debian's
# pybind11-dev) for the python3 found on PATH first (a virtual environment's or pyenv's before the
# system's), and installed by `cmake --install BUILD --component python` into that interpreter's platlib.
# On by default when Python's headers and pybind11 are found, except in sanitizer and fuzz builds, whose
# instrumented libraries an ordinary interpreter cannot load.
set(Python_FIND_UNVERSIONED_NAMES FIRST)  # `python3` as PATH has it, before python3.X
find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()

set(metree_python_default OFF)
if(NOT Python_FOUND)
  set(metree_python_why "no Python interpreter with its headers was found (python3-dev)")
elseif(NOT pybind11_FOUND)
  set(metree_python_why "pybind11 was not found (pybind11-dev)")
elseif(METREE_SANITIZE OR METREE_BUILD_FUZZERS)
  set(metree_python_why "sanitizer and fuzz builds do not build it")
else()
  set(metree_python_default ON)
endif()
option(METREE_BUILD_PYTHON "Build the Python module metree (pybind11)" ${metree_python_default})

if(METREE_BUILD_PYTHON)
  if(NOT Python_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "METREE_BUILD_PYTHON is ON but ${metree_python_why}; scripts/setup.sh installs them")
  endif()
  message(STATUS "metree: the Python module is built for ${Python_EXECUTABLE} (${Python_VERSION}, pybind11 ${pybind11_VERSION})")
elseif(metree_python_default)
  message(STATUS "metree: the Python module is not built (METREE_BUILD_PYTHON=OFF)")
else()
  message(STATUS "metree: the Python module is not built: ${metree_python_why} (scripts/setup.sh installs pybind11-dev and python3-dev)")
endif()
