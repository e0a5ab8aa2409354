target_sources(metree PRIVATE leaf_key.cpp delaunay_subdivision.cpp cell_cutting.cpp tessellate_leaf.cpp smoothing.cpp
                              assemble.cpp tetrahedra.cpp)
