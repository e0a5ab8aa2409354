#pragma once
// The reference Assemble_Voronoi_Surfaces (docs/voronoi.md): the formulas of metree/voronoi.hpp
// evaluated with CGAL's rational constructions on every piece, in ordered maps. Plain and slow; the
// fast voronoi::assemble_voronoi_surfaces must return exactly what it returns, and hands it every mesh
// it cannot take itself.
#include "metree/kernel/box_data.hpp"
#include "metree/kernel/mesh.hpp"

namespace metree::voronoi::reference {

/// The same contract as voronoi::assemble_voronoi_surfaces, the same throws.
Box_data assemble_voronoi_surfaces(const Mesh& mesh);

}  // namespace metree::voronoi::reference
