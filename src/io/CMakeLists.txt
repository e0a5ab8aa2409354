# The io stage (docs/io.md): mesh writers and readers for Gmsh MSH, VTK .vtu, TetGen and points.csv.
target_sources(metree PRIVATE box_data.cpp faces.cpp files.cpp msh_reader.cpp msh_writer.cpp points_csv.cpp tetgen_reader.cpp text.cpp
                              vtu_reader.cpp vtu_writer.cpp)
