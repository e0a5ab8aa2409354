# Algorithm 3 and the tessellation of the leaves into the mesh (docs/tessellate.md; Sections 3.4, 3.5, 4.4.2).
metree_stage_library(tessellate
  SOURCES leaf_key.cpp leaf_edge_table.cpp extent_ratios.cpp delaunay_subdivision.cpp cell_cutting.cpp tessellate_leaf.cpp smoothing.cpp changed_leaves.cpp assemble.cpp
          encroachment.cpp
          tetrahedra.cpp
  USES balance)
