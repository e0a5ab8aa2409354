# The checkers (docs/check.md): exact verdicts on plain mesh data, independent of the mesher: they use
# only the kernel. The fast checkers and, in reference/, the simple all-rational ones they are tested
# against.
set(metree_check_fast box_data.cpp conformity.cpp covered_faces.cpp delaunay.cpp enclosure_tree.cpp exact.cpp faces.cpp
    findings.cpp hull_theorem_4.cpp mesh_geometry.cpp report.cpp theorem_4.cpp voronoi.cpp)
set(metree_check_reference reference/box_tree.cpp reference/check_mesh.cpp reference/conformity.cpp
    reference/delaunay.cpp reference/theorem_4.cpp reference/voronoi.cpp)
metree_stage_library(check SOURCES ${metree_check_fast} ${metree_check_reference} USES kernel)
# A fast checker and its reference share names (Box, Box_tree): each set is its own translation unit.
set_target_properties(metree_check PROPERTIES UNITY_BUILD_MODE GROUP)
set_source_files_properties(${metree_check_fast} PROPERTIES UNITY_GROUP fast)
set_source_files_properties(${metree_check_reference} PROPERTIES UNITY_GROUP reference)
