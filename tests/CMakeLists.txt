find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# One test executable per pipeline stage, labelled with the stage (ctest -L element).
# RapidCheck reads its settings from RC_PARAMS (METREE_RC_PARAMS below). The seed is new on every run,
# so each run explores new cases; a failure prints the seed and a `reproduce` string to replay it.
#
# The test executables share one precompiled header (METREE_PRECOMPILED_HEADERS): GoogleTest, RapidCheck
# and the exact kernel (CGAL, GMP) take about ten seconds of every test file's compile time otherwise.
add_library(metree_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/pch.cpp)
target_link_libraries(metree_test_pch PRIVATE metree_testing metree_warnings GTest::gtest rapidcheck rapidcheck_gtest)
if(METREE_PRECOMPILED_HEADERS)
  target_precompile_headers(metree_test_pch PRIVATE <gtest/gtest.h> <rapidcheck.h> <rapidcheck/gtest.h>
                            <metree/kernel.hpp>)
endif()

function(metree_stage_tests stage)
  add_executable(metree_${stage}_tests ${ARGN})
  target_link_libraries(metree_${stage}_tests PRIVATE metree_testing metree_warnings
                        GTest::gtest_main rapidcheck rapidcheck_gtest)
  if(METREE_PRECOMPILED_HEADERS)
    target_precompile_headers(metree_${stage}_tests REUSE_FROM metree_test_pch)
  endif()
  gtest_discover_tests(metree_${stage}_tests
    TEST_PREFIX "${stage}."
    PROPERTIES LABELS "${stage}" ENVIRONMENT "RC_PARAMS=${METREE_RC_PARAMS}"
    DISCOVERY_TIMEOUT 60)
endfunction()

set(METREE_RC_PARAMS "max_success=300" CACHE STRING "RapidCheck parameters for the property tests")

# Tests that run the command line and expect an exit status and output (cli/expect_status.cmake). Each
# case is "name|argument|...|status|regular expression"; the test PREFIX.name runs metree with the
# arguments, and gets the LABELS and FIXTURES (FIXTURES_REQUIRED) given.
function(metree_status_tests prefix)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "FIXTURES" "LABELS;CASES")
  foreach(case IN LISTS arg_CASES)
    string(REPLACE "|" ";" fields "${case}")
    list(POP_FRONT fields name)
    list(POP_BACK fields expect)
    list(POP_BACK fields status)
    string(REPLACE ";" "|" arguments "${fields}")
    add_test(NAME ${prefix}.${name}
             COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> "-DARGS=${arguments}" -DEXPECT_STATUS=${status}
                     "-DEXPECT_OUTPUT=${expect}" -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_status.cmake)
    set_tests_properties(${prefix}.${name} PROPERTIES LABELS "${arg_LABELS}")
    if(arg_FIXTURES)
      set_tests_properties(${prefix}.${name} PROPERTIES FIXTURES_REQUIRED "${arg_FIXTURES}")
    endif()
  endforeach()
endfunction()

foreach(stage kernel element geometry generate forest balance tessellate voronoi io check solve pipeline cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
# Not a stage: faults injected into the command line as a whole.
add_subdirectory(fault)

# The Python module's pytest files, when it is built (METREE_BUILD_PYTHON, docs/python.md).
if(METREE_WITH_PYTHON)
  add_subdirectory(python)
endif()
