# The io stage (docs/io.md): mesh writers and readers for Gmsh MSH, VTK .vtu, TetGen and points.csv, on
# the kernel's plain mesh and box data.
metree_stage_library(io
  SOURCES box_data.cpp faces.cpp files.cpp msh_reader.cpp msh_writer.cpp points_csv.cpp tetgen_reader.cpp text.cpp
          vtu_reader.cpp vtu_writer.cpp
  USES kernel)
