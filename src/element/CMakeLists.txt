# The element algebra (docs/element.md): macro-element types, cube symmetries, regular refinement.
metree_stage_library(element SOURCES symmetry.cpp element.cpp split.cpp USES kernel)
