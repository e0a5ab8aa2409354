target_sources(metree PRIVATE symmetry.cpp element.cpp split.cpp)
