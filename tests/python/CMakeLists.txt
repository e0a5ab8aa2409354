# The Python module's tests (docs/python.md, "Tests"): pytest files run by Debian's python3, which has
# numpy, meshio and pytest (scripts/setup.sh), with the build tree's package on PYTHONPATH and the
# metree executable to compare with; no bytecode is written into the source tree. One ctest test per
# file; none is skipped when a package is missing.
find_program(METREE_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
file(GLOB metree_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS metree_python_tests)
  get_filename_component(name ${file} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME python.${name}
           COMMAND ${METREE_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS python
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${PROJECT_BINARY_DIR}/python;METREE_EXECUTABLE=$<TARGET_FILE:metree_cli>;METREE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
