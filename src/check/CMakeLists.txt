# The checkers (docs/check.md): exact verdicts on plain mesh data, independent of the mesher: they use
# only the kernel. The fast checkers and, in reference/, the simple all-rational ones they are tested
# against.
metree_stage_library(check
  SOURCES box_data.cpp conformity.cpp covered_faces.cpp delaunay.cpp enclosure_tree.cpp exact.cpp faces.cpp findings.cpp hull_theorem_4.cpp
          mesh_geometry.cpp report.cpp theorem_4.cpp voronoi.cpp
          reference/box_tree.cpp reference/check_mesh.cpp reference/conformity.cpp reference/delaunay.cpp
          reference/theorem_4.cpp reference/voronoi.cpp
  USES kernel)
