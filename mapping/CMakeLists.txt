# texmap_mapping: surfaces (S), projections (O), per-corner assignment, UV quality.
add_library(texmap_mapping STATIC
  uv_quality.cpp
)
target_include_directories(texmap_mapping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(texmap_mapping PUBLIC texmap_mesh)
