# Fuzz harnesses (fuzz/README.md). One harness per stage, fuzz/<stage>_fuzzer.cpp, sharing fuzz/decode.h.
#
# Always: <stage>_fuzzer_replay, the harness with fuzz/replay_main.cpp, built by any compiler, runs the
# committed corpus fuzz/corpus/<stage>/ as the ctest test fuzz.<stage>.replay (label "fuzz").
# With METREE_BUILD_FUZZERS (clang only): <stage>_fuzzer, the libFuzzer binary, with AddressSanitizer
# and UBSan; the libraries (every stage's and metree_testing) are then compiled with coverage
# instrumentation (-fsanitize=fuzzer-no-link) and the same sanitizers, so libFuzzer is guided by the
# library's branches, not just the harness's.
set(metree_fuzz_stages element kernel geometry generate forest balance tessellate voronoi check io solve)

if(METREE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "METREE_BUILD_FUZZERS needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14; "
                        "${CMAKE_CXX_COMPILER_ID} cannot build the fuzzers (the replay executables build anywhere)")
  endif()
  set(metree_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # Every executable that links the instrumented library (the replays, the CLI, the tests of this build
  # tree) also links the sanitizer runtimes, which define the coverage callbacks as no-ops.
  get_property(metree_library_targets GLOBAL PROPERTY METREE_LIBRARY_TARGETS)
  foreach(library IN LISTS metree_library_targets)
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link ${metree_fuzz_sanitizers})
  endforeach()
  target_link_options(metree_kernel INTERFACE -fsanitize=address,undefined)
endif()

# `metree_fuzzers` builds the libFuzzer binaries alone (what fuzz/run.sh runs), not the CLI and replays.
if(METREE_BUILD_FUZZERS)
  add_custom_target(metree_fuzzers)
endif()

foreach(stage IN LISTS metree_fuzz_stages)
  add_executable(${stage}_fuzzer_replay ${stage}_fuzzer.cpp replay_main.cpp)
  target_link_libraries(${stage}_fuzzer_replay PRIVATE metree_testing metree_warnings)
  if(METREE_BUILD_FUZZERS)
    target_compile_options(${stage}_fuzzer_replay PRIVATE ${metree_fuzz_sanitizers})
  endif()
  add_test(NAME fuzz.${stage}.replay
           COMMAND ${stage}_fuzzer_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${stage})
  # The replays of the big corpora (tessellate, generate: one to two minutes) start first, so that ctest -j2
  # does not end on one of them alone.
  set_tests_properties(fuzz.${stage}.replay PROPERTIES LABELS fuzz COST 1000)

  if(METREE_BUILD_FUZZERS)
    add_executable(${stage}_fuzzer ${stage}_fuzzer.cpp)
    target_link_libraries(${stage}_fuzzer PRIVATE metree_testing metree_warnings)
    target_compile_options(${stage}_fuzzer PRIVATE -fsanitize=fuzzer ${metree_fuzz_sanitizers})
    target_link_options(${stage}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    add_dependencies(metree_fuzzers ${stage}_fuzzer)
  endif()
endforeach()
