# METREE_BUILD_PYTHON (docs/python.md): the Python module `metree`, built from pybind11 (Debian's
# pybind11-dev) for the python3 found on PATH first (a virtual environment's or pyenv's before the
# system's), and installed by `cmake --install BUILD --component python` into that interpreter's platlib.
# Built when Python's headers and pybind11 are found, except in sanitizer and fuzz builds, whose
# instrumented libraries an ordinary interpreter cannot load.
set(Python_FIND_UNVERSIONED_NAMES FIRST)  # `python3` as PATH has it, before python3.X
find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()

# METREE_BUILD_PYTHON is ON, OFF or AUTO (the default): decided anew at every configure, so that a
# build tree configured before pybind11 was installed builds the module after it.
set(METREE_BUILD_PYTHON AUTO CACHE STRING "Build the Python module metree (pybind11): ON, OFF or AUTO (when pybind11 and Python's headers are found)")
set_property(CACHE METREE_BUILD_PYTHON PROPERTY STRINGS ON OFF AUTO)
if(NOT Python_FOUND)
  set(metree_python_missing "no Python interpreter with its headers was found (python3-dev)")
elseif(NOT pybind11_FOUND)
  set(metree_python_missing "pybind11 was not found (pybind11-dev)")
endif()

if(METREE_BUILD_PYTHON STREQUAL "AUTO")
  if(metree_python_missing)
    set(METREE_WITH_PYTHON OFF)
    set(metree_python_why "${metree_python_missing}; scripts/setup.sh installs pybind11-dev and python3-dev")
  elseif(METREE_SANITIZE OR METREE_BUILD_FUZZERS)
    set(METREE_WITH_PYTHON OFF)
    set(metree_python_why "sanitizer and fuzz builds do not build it (METREE_BUILD_PYTHON=ON does)")
  else()
    set(METREE_WITH_PYTHON ON)
  endif()
elseif(METREE_BUILD_PYTHON)
  if(metree_python_missing)
    message(FATAL_ERROR "METREE_BUILD_PYTHON is ON but ${metree_python_missing}; scripts/setup.sh installs them")
  endif()
  set(METREE_WITH_PYTHON ON)
else()
  set(METREE_WITH_PYTHON OFF)
  set(metree_python_why "METREE_BUILD_PYTHON=OFF")
endif()

if(METREE_WITH_PYTHON)
  message(STATUS "metree: the Python module is built for ${Python_EXECUTABLE} (${Python_VERSION}, pybind11 ${pybind11_VERSION})")
else()
  message(STATUS "metree: the Python module is NOT built: ${metree_python_why}")
endif()
