# The Python module `metree` (docs/python.md): the package python/metree (pure Python: the API, numpy
# and meshio conversions) around the compiled extension metree._metree (python/src, pybind11), which
# calls the pipeline library as the command line does. A client of the library like src/cli: no stage
# sees it.
#
# The build tree holds the importable package: PYTHONPATH=BUILD/python (the tests, tests/python).
# `cmake --install BUILD --component python` installs it into the interpreter's platlib.
set(metree_package_dir ${PROJECT_BINARY_DIR}/python/metree)

file(GLOB metree_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(metree_python MODULE NO_EXTRAS ${metree_python_sources})
set_target_properties(metree_python PROPERTIES OUTPUT_NAME _metree LIBRARY_OUTPUT_DIRECTORY ${metree_package_dir})
target_link_libraries(metree_python PRIVATE metree_pipeline metree_warnings)
# The wedge's VTK order (io's one table of it), for cells given in VTK's order.
target_include_directories(metree_python PRIVATE ${PROJECT_SOURCE_DIR}/src)

file(GLOB metree_python_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/metree
     ${CMAKE_CURRENT_SOURCE_DIR}/metree/*.py)
foreach(file IN LISTS metree_python_files)
  configure_file(metree/${file} ${metree_package_dir}/${file} COPYONLY)
endforeach()

execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE metree_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(METREE_PYTHON_INSTALL_DIR ${metree_platlib} CACHE PATH
    "Where `cmake --install --component python` puts the package metree (default: the platlib of ${Python_EXECUTABLE})")
install(TARGETS metree_python LIBRARY DESTINATION ${METREE_PYTHON_INSTALL_DIR}/metree COMPONENT python)
list(TRANSFORM metree_python_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/metree/)
install(FILES ${metree_python_files} DESTINATION ${METREE_PYTHON_INSTALL_DIR}/metree COMPONENT python)
