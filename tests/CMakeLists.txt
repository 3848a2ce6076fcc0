find_package(GTest REQUIRED)
include(GoogleTest)

# The tests, tools and benchmarks run from the build tree, away from the texmap executable: every file of theirs that
# includes mapping/texture/image.h registers the OpenImageIO module's build-tree path (the library bakes none in).
add_compile_definitions(TEXMAP_IMAGEIO_MODULE_PATH="$<TARGET_FILE:texmap_imageio>")

# far_reference: OpenSubdiv Far's own evaluation (adaptive PatchTable, uniform refinement), the tests' and
# benchmarks' second method against Bfr; test-only, so not in the product.
add_library(texmap_testsupport STATIC support/shapes.cpp support/test_util.cpp support/gltf_builder.cpp support/patch_distance.cpp support/far_reference.cpp
            support/map_point.cpp)
target_include_directories(texmap_testsupport PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(texmap_testsupport PUBLIC texmap_patch texmap_mapping texmap_mesh nlohmann_json::nlohmann_json PRIVATE OpenSubdiv::osdCPU TBB::tbb)

# CGAL's AABB_tree as the ray engine's independent reference (its own library: CGAL's flags and compile time stay here).
add_library(texmap_cgalref STATIC support/cgal_reference.cpp)
target_include_directories(texmap_cgalref PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(texmap_cgalref PUBLIC texmap_mesh PRIVATE CGAL::CGAL)

add_executable(texmap_tangent_frames tools/tangent_frames.cpp)
target_link_libraries(texmap_tangent_frames PRIVATE texmap_testsupport texmap_mapping)

add_executable(texmap_normal_map_error tools/normal_map_error.cpp)
target_link_libraries(texmap_normal_map_error PRIVATE texmap_mapping)

add_executable(texmap_make_samples tools/make_samples.cpp)
target_link_libraries(texmap_make_samples PRIVATE texmap_testsupport texmap_patch texmap_mapping)

file(GLOB_RECURSE TEXMAP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mesh/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/mapping/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(texmap_tests ${TEXMAP_TEST_SOURCES})
target_link_libraries(texmap_tests PRIVATE texmap_testsupport texmap_cgalref texmap_hypertexture texmap_patch texmap_mapping texmap_mesh draco::draco GTest::gtest GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(texmap_tests PRIVATE
  TEXMAP_BINARY="$<TARGET_FILE:texmap>"
  TEXMAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  TEXMAP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TEXMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(texmap_tests texmap)
gtest_discover_tests(texmap_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Benchmarks: built with the tests, run by hand (README); a tiny run of each is a ctest smoke test.
add_executable(texmap_bench_io bench/bench_io.cpp)
find_package(tinyobjloader CONFIG REQUIRED)
target_link_libraries(texmap_bench_io PRIVATE texmap_testsupport texmap_mesh tinyobjloader::tinyobjloader)
add_test(NAME bench_io_smoke COMMAND texmap_bench_io --triangles 20000 --dir ${CMAKE_CURRENT_BINARY_DIR})

add_executable(texmap_bench_first_touch bench/bench_first_touch.cpp)
target_link_libraries(texmap_bench_first_touch PRIVATE texmap_mesh)
add_test(NAME bench_first_touch_smoke COMMAND texmap_bench_first_touch --mb 8 --rounds 1)
add_test(NAME bench_first_touch_file_smoke COMMAND texmap_bench_first_touch --file $<TARGET_FILE:texmap_bench_first_touch>)

add_executable(texmap_bench_project bench/bench_project.cpp)
target_link_libraries(texmap_bench_project PRIVATE texmap_testsupport texmap_mapping TBB::tbb)
add_test(NAME bench_project_smoke COMMAND texmap_bench_project --triangles 20000)

add_executable(texmap_bench_texture bench/bench_texture.cpp)
target_link_libraries(texmap_bench_texture PRIVATE texmap_mapping texmap_mesh OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
target_include_directories(texmap_bench_texture PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME bench_texture_smoke COMMAND texmap_bench_texture --size 256 --lookups 100)

add_executable(texmap_bench_bump bench/bench_bump.cpp)
target_link_libraries(texmap_bench_bump PRIVATE texmap_testsupport texmap_mapping)
add_test(NAME bench_bump_smoke COMMAND texmap_bench_bump --triangles 2000 --size 64)

add_executable(texmap_bench_envmap bench/bench_envmap.cpp)
target_link_libraries(texmap_bench_envmap PRIVATE texmap_testsupport texmap_mapping OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
add_test(NAME bench_envmap_smoke COMMAND texmap_bench_envmap --triangles 2000 --lookups 50)

add_executable(texmap_bench_displace bench/bench_displace.cpp)
target_link_libraries(texmap_bench_displace PRIVATE texmap_testsupport texmap_mapping)
add_test(NAME bench_displace_smoke COMMAND texmap_bench_displace --quick)

add_executable(texmap_bench_noise bench/bench_noise.cpp)
target_link_libraries(texmap_bench_noise PRIVATE texmap_mapping)
target_include_directories(texmap_bench_noise PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME bench_noise_smoke COMMAND texmap_bench_noise --evals 20000)

add_executable(texmap_bench_patch bench/bench_patch.cpp)
target_link_libraries(texmap_bench_patch PRIVATE texmap_testsupport texmap_patch texmap_mapping TBB::tbb)
target_include_directories(texmap_bench_patch PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME bench_patch_smoke COMMAND texmap_bench_patch --quick)

add_executable(texmap_bench_ray bench/bench_ray.cpp)
target_link_libraries(texmap_bench_ray PRIVATE texmap_testsupport texmap_cgalref texmap_mapping TBB::tbb)
add_test(NAME bench_ray_smoke COMMAND texmap_bench_ray --triangles 20000 --queries 20000)

# texmap's tangents against the MikkTSpace reference (npm's mikktspace under node; skipped without node or the registry).
add_test(NAME mikktspace_oracle COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/mikktspace_compare.sh ${PROJECT_BINARY_DIR})
set_tests_properties(mikktspace_oracle PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# Every kind of glTF texmap writes through the Khronos validator (npm gltf-validator under node), and the interchange
# with Blender 3.4 (its export read, texmap's output imported); each skipped where its tool is missing.
add_test(NAME gltf_validator COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/gltf_validator.sh ${PROJECT_BINARY_DIR})
set_tests_properties(gltf_validator PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME blender_gltf_interchange COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/blender_gltf_interchange.sh ${PROJECT_BINARY_DIR})
set_tests_properties(blender_gltf_interchange PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

texmap_own_code(texmap_testsupport texmap_cgalref texmap_tangent_frames texmap_normal_map_error texmap_make_samples texmap_bench_first_touch
                texmap_tests texmap_bench_io texmap_bench_project texmap_bench_texture texmap_bench_bump texmap_bench_envmap
                texmap_bench_displace texmap_bench_noise texmap_bench_patch texmap_bench_ray)

add_subdirectory(fuzz)

# find_package(texmap) from another project: install into a temporary prefix, build tests/consumer against it, run it.
add_test(NAME consumer_find_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR})
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 600)

# The Snakemake workflow of tests/workflow on the samples in data/, with one broken asset (snakemake --cores 2).
add_test(NAME workflow_snakemake COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/workflow/run_test.sh $<TARGET_FILE:texmap>)
set_tests_properties(workflow_snakemake PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
