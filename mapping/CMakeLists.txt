# texmap_mapping: surfaces (S), projections (O), per-corner assignment over a mesh, UV quality; the ray engine
# (Embree 3, inside ray/ray_engine.cpp only).
add_library(texmap_mapping STATIC
  bake/bake.cpp
  bump/bump.cpp
  bump/normal_map.cpp
  bump/tangent_frames.cpp
  bump/surface_derivatives.cpp
  displace/displace.cpp
  envmap/cube_map.cpp
  procedural/noise.cpp
  procedural/solid_texture.cpp
  procedural/volume.cpp
  envmap/environment.cpp
  envmap/envmap_bake.cpp
  envmap/latlong.cpp
  project/fit_surface.cpp
  project/frame.cpp
  refine/polygon_soup.cpp
  refine/split_faces_at.cpp
  refine/refine_loop.cpp
  project/project_mesh.cpp
  project/surfaces/mesh_target.cpp
  project/surfaces/quartic.cpp
  ray/ray_engine.cpp
  uv_quality.cpp
  preview/render_view.cpp
  preview/tiny_font.cpp
  preview/uv_layout.cpp
  texture/image_loader.cpp
  texture/mip_pyramid.cpp
  texture/summed_area_table.cpp
  texture/udim_texture.cpp
  texture/texture.cpp
)
target_include_directories(texmap_mapping PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/texmap>)
set_target_properties(texmap_mapping PROPERTIES EXPORT_NAME mapping)
target_link_libraries(texmap_mapping PUBLIC texmap_mesh PRIVATE TBB::tbb Eigen3::Eigen embree ${CMAKE_DL_LIBS})

# OpenImageIO lives in a module loaded on first use (see texture/image_io.cpp), next to the texmap executable.
add_library(texmap_imageio MODULE texture/image_io.cpp)
target_include_directories(texmap_imageio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(texmap_imageio PRIVATE texmap_mesh OpenImageIO::OpenImageIO)
set_target_properties(texmap_imageio PROPERTIES POSITION_INDEPENDENT_CODE ON LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/cli)
target_compile_definitions(texmap_mapping PRIVATE TEXMAP_IMAGEIO_INSTALL_PATH="${CMAKE_INSTALL_FULL_LIBDIR}/texmap/$<TARGET_FILE_NAME:texmap_imageio>")
add_dependencies(texmap_mapping texmap_imageio)

# CGAL in one translation unit of its own library (it adds -frounding-math to every file it touches, and its headers
# are slow to compile).
add_library(texmap_hypertexture STATIC hypertexture/hypertexture_cgal.cpp)
target_include_directories(texmap_hypertexture PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/texmap>)
set_target_properties(texmap_hypertexture PROPERTIES EXPORT_NAME hypertexture)
target_link_libraries(texmap_hypertexture PUBLIC texmap_mapping texmap_mesh PRIVATE CGAL::CGAL)

# Bicubic patches: OpenSubdiv (Far topology, Bfr surfaces and tessellation) and Bezier patch sets; OpenSubdiv types
# stay inside these files.
add_library(texmap_patch STATIC
  patch/bezier_patches.cpp
  patch/far_topology.cpp
  patch/ngon_layout.cpp
  patch/patch_atlas.cpp
  patch/patch_set.cpp
  patch/subdiv_patches.cpp
  patch/tessellate_patches.cpp
)
target_include_directories(texmap_patch PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/texmap>)
set_target_properties(texmap_patch PROPERTIES EXPORT_NAME patch)
target_link_libraries(texmap_patch PUBLIC texmap_mapping texmap_mesh PRIVATE OpenSubdiv::osdCPU TBB::tbb)
texmap_own_code(texmap_mapping texmap_imageio texmap_hypertexture texmap_patch)
