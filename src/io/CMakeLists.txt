# The io stage (docs/io.md): mesh writers and readers for Gmsh MSH, VTK .vtu and .vtk, Medit .mesh, TetGen
# and points.csv, on the kernel's plain mesh and box data. zlib inflates compressed VTU data arrays.
find_package(ZLIB REQUIRED)
metree_stage_library(io
  SOURCES binary.cpp box_data.cpp faces.cpp files.cpp medit_reader.cpp vtk_cells.cpp msh_reader.cpp msh_writer.cpp points_csv.cpp
          tetgen_reader.cpp text.cpp vtk_reader.cpp vtu_arrays.cpp vtu_reader.cpp vtu_writer.cpp
  USES kernel)
target_link_libraries(metree_io PRIVATE ZLIB::ZLIB)
