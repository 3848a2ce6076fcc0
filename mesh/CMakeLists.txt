# texmap_mesh: the mesh type, reading and writing (OpenMesh, Draco), validation and statistics.
add_library(texmap_mesh STATIC
  atomic_file.cpp
  shortest_double.cpp
  centroid.cpp
  normals.cpp
  bulk_connectivity.cpp
  bulk_vector.cpp
  block_writer.cpp
  obj_parallel_read.cpp
  diagnostics.cpp
  draco_format.cpp
  file_facts.cpp
  file_bytes.cpp
  gltf_assemble.cpp
  gltf_document.cpp
  gltf_primitive.cpp
  gltf_scene.cpp
  mesh.cpp
  openmesh_properties.cpp
  mesh_io.cpp
  mesh_soup.cpp
  mesh_stats.cpp
  udim.cpp
  utf8.cpp
  obj_format.cpp
  off_stl_format.cpp
  ply_format.cpp
  silence_openmesh.cpp
)
set_target_properties(texmap_mesh PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(texmap_mesh PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/texmap>)
set_target_properties(texmap_mesh PROPERTIES EXPORT_NAME mesh)
target_compile_definitions(texmap_mesh PUBLIC _USE_MATH_DEFINES)
target_link_libraries(texmap_mesh PUBLIC OpenMeshCore PRIVATE draco::draco nlohmann_json::nlohmann_json TBB::tbb)
texmap_own_code(texmap_mesh)
