# Fault injection (docs/testing.md, "Fault injection"): `metree` killed while writing, writes that fail
# (disk full, quota, I/O error, ulimit -f), a memory limit, unreadable and wrong-kind paths, and
# pathological numbers, each judged by its exit status, its message and what is left on disk.
# inject.cpp is preloaded (LD_PRELOAD) to kill the process or fail a call at a chosen write, rename or
# removal, so metree carries no test hook.
add_library(metree_fault_inject MODULE inject.cpp)
target_link_libraries(metree_fault_inject PRIVATE metree_warnings ${CMAKE_DL_LIBS})
set_target_properties(metree_fault_inject PROPERTIES PREFIX "")

foreach(case IN ITEMS killed_while_writing write_fails file_size_limit memory_limit unreadable_input wrong_kind_of_path)
  add_test(NAME fault.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fault_injection.sh $<TARGET_FILE:metree_cli>
                   $<TARGET_FILE:metree_fault_inject> ${PROJECT_SOURCE_DIR}/examples ${case})
  set_tests_properties(fault.${case} PROPERTIES LABELS fault TIMEOUT 300 FAIL_REGULAR_EXPRESSION "FAIL: ")
endforeach()

add_test(NAME fault.pathological_numbers
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/pathological_numbers.py $<TARGET_FILE:metree_cli>)
set_tests_properties(fault.pathological_numbers PROPERTIES LABELS fault TIMEOUT 300)
