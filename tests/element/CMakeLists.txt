metree_stage_tests(element topology_test.cpp symmetry_test.cpp split_test.cpp split_properties.cpp)
