target_sources(metree PRIVATE voronoi.cpp)
