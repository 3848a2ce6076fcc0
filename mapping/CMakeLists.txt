# texmap_mapping: surfaces (S), projections (O), per-corner assignment over a mesh, UV quality.
add_library(texmap_mapping STATIC
  fit_surface.cpp
  frame.cpp
  project_mesh.cpp
  uv_quality.cpp
  texture/image_io.cpp
  texture/mip_pyramid.cpp
  texture/summed_area_table.cpp
  texture/texture.cpp
)
target_include_directories(texmap_mapping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(texmap_mapping PUBLIC texmap_mesh PRIVATE TBB::tbb OpenImageIO::OpenImageIO)
