# The checkers (docs/check.md): exact verdicts on plain mesh data, independent of the mesher.
target_sources(metree PRIVATE box_data.cpp box_tree.cpp conformity.cpp delaunay.cpp exact.cpp report.cpp theorem_4.cpp voronoi.cpp)
