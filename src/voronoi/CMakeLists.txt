# Assemble_Voronoi_Surfaces: exact box-method data of a Delaunay mesh (docs/voronoi.md; Section 4.5).
# It needs only the kernel's plain mesh data, not the forest that made the mesh.
metree_stage_library(voronoi SOURCES fraction_sum.cpp lattice_points.cpp reference.cpp voronoi.cpp USES kernel)
