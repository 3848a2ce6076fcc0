# Fuzz targets (see fuzz_target.h). Two ways:
#   -DTEXMAP_FUZZ=ON with clang: one libFuzzer executable per target, texmap_fuzz_<name> (top-level CMakeLists.txt
#   builds only what they need in that mode);
#   otherwise: texmap_fuzz_replay, run by ctest over corpus/ and regressions/.
set(TEXMAP_FUZZ_TARGETS obj ply off stl drc bpt image roundtrip gltf)
set(_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

if(TEXMAP_FUZZ)
  # The readers the targets reach, compiled with the sanitizers (the mesh library comes from mesh/).
  add_library(texmap_fuzz_readers STATIC
    ${PROJECT_SOURCE_DIR}/mapping/patch/bezier_patches.cpp
    ${PROJECT_SOURCE_DIR}/mapping/patch/patch_set.cpp
    ${PROJECT_SOURCE_DIR}/mapping/texture/image_loader.cpp
    ${_fuzz_dir}/fuzz_support.cpp)
  target_include_directories(texmap_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(texmap_fuzz_readers PUBLIC texmap_mesh ${CMAKE_DL_LIBS})
  add_library(texmap_fuzz_imageio MODULE ${PROJECT_SOURCE_DIR}/mapping/texture/image_io.cpp)
  target_include_directories(texmap_fuzz_imageio PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(texmap_fuzz_imageio PRIVATE texmap_mesh OpenImageIO::OpenImageIO)
  # image_loader.cpp registers the module's build-tree path through image.h (the library bakes none in).
  target_compile_definitions(texmap_fuzz_readers PRIVATE TEXMAP_IMAGEIO_MODULE_PATH="$<TARGET_FILE:texmap_fuzz_imageio>")
  add_dependencies(texmap_fuzz_readers texmap_fuzz_imageio)
  foreach(t ${TEXMAP_FUZZ_TARGETS})
    add_executable(texmap_fuzz_${t} ${_fuzz_dir}/fuzz_${t}.cpp)
    target_compile_definitions(texmap_fuzz_${t} PRIVATE TEXMAP_LIBFUZZER)
    target_link_libraries(texmap_fuzz_${t} PRIVATE texmap_fuzz_readers)
    target_link_options(texmap_fuzz_${t} PRIVATE -fsanitize=fuzzer)
    texmap_own_code(texmap_fuzz_${t})
  endforeach()
  texmap_own_code(texmap_fuzz_readers texmap_fuzz_imageio)
else()
  set(_sources ${_fuzz_dir}/replay_main.cpp ${_fuzz_dir}/fuzz_support.cpp)
  foreach(t ${TEXMAP_FUZZ_TARGETS})
    list(APPEND _sources ${_fuzz_dir}/fuzz_${t}.cpp)
  endforeach()
  add_executable(texmap_fuzz_replay ${_sources})
  target_include_directories(texmap_fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(texmap_fuzz_replay PRIVATE texmap_patch texmap_mapping texmap_mesh)
  texmap_own_code(texmap_fuzz_replay)
  add_test(NAME fuzz_replay COMMAND texmap_fuzz_replay ${_fuzz_dir}/corpus ${_fuzz_dir}/regressions)
endif()
