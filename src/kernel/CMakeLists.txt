target_sources(metree PRIVATE decimal.cpp lattice.cpp polytope.cpp)
