# The checkers (docs/check.md): exact verdicts on plain mesh data, independent of the mesher: they use
# only the kernel.
metree_stage_library(check
  SOURCES box_data.cpp box_tree.cpp conformity.cpp delaunay.cpp exact.cpp findings.cpp report.cpp theorem_4.cpp voronoi.cpp
  USES kernel)
