cmake_minimum_required(VERSION 3.20)
project(texmap VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(TEXMAP_BUILD_TESTS "Build the GoogleTest suites and benchmarks" ON)
option(TEXMAP_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang; -fsanitize=fuzzer,address,undefined)" OFF)

# ---- Dependencies: all from Debian's packages (see ../shared/DEPENDENCIES.md) ----
# OpenMesh first and in CONFIG mode: CGAL ships a FindOpenMesh.cmake that fails against Debian's config.
find_package(OpenMesh CONFIG REQUIRED)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(OpenImageIO 2.4 CONFIG REQUIRED)
find_package(draco REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.10 CONFIG REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# OpenImageIO's exported target lists /usr/include/opencv4, which is not installed: drop missing paths.
foreach(tgt OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${tgt})
    get_target_property(_inc ${tgt} INTERFACE_INCLUDE_DIRECTORIES)
    if(_inc)
      set(_kept "")
      foreach(d ${_inc})
        if(EXISTS "${d}" OR d MATCHES "^\\$<")
          list(APPEND _kept "${d}")
        endif()
      endforeach()
      set_target_properties(${tgt} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_kept}")
    endif()
  endif()
endforeach()

# OpenSubdiv 3.5's CMake config names libosdCPU.a, which Debian does not ship: wrap header and library ourselves.
find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
find_library(OPENSUBDIV_CPU_LIBRARY osdCPU REQUIRED)
add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
set_target_properties(OpenSubdiv::osdCPU PROPERTIES
  IMPORTED_LOCATION "${OPENSUBDIV_CPU_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${OPENSUBDIV_INCLUDE_DIR}")

option(TEXMAP_WERROR "Treat the project's own warnings as errors (CI sets it)" OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # -Wshadow: a shadowed per-thread accumulator once hid the real one (project_mesh.cpp's assign()).
  add_compile_options(-Wall -Wextra -Wshadow -Wno-unused-parameter)
  if(TEXMAP_WERROR)
    add_compile_options(-Werror)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # GCC 12's false positives in libstdc++'s allocator inlined into OpenMesh's property vectors (reported at
      # new_allocator.h / stl_vector.h, so no pragma at the OpenMesh include reaches them): still shown, not errors.
      add_compile_options(-Wno-error=maybe-uninitialized -Wno-error=aggressive-loop-optimizations)
    endif()
  endif()
endif()

if(TEXMAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TEXMAP_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(mesh)
  add_subdirectory(tests/fuzz)
  return()
endif()

include(GNUInstallDirs)
add_subdirectory(mesh)
add_subdirectory(mapping)
add_subdirectory(cli)

# ---- Install: the libraries, their headers, the image module, the executable, and find_package(texmap CONFIG) ----
include(CMakePackageConfigHelpers)
set(TEXMAP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/texmap)
install(TARGETS texmap_mesh texmap_mapping texmap_patch texmap_hypertexture EXPORT texmapTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/texmap)
install(TARGETS texmap_imageio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/texmap)
install(TARGETS texmap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY mesh mapping DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/texmap FILES_MATCHING PATTERN "*.h")
install(EXPORT texmapTargets NAMESPACE texmap:: DESTINATION ${TEXMAP_CMAKE_DIR})
configure_package_config_file(cmake/texmapConfig.cmake.in ${PROJECT_BINARY_DIR}/texmapConfig.cmake INSTALL_DESTINATION ${TEXMAP_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/texmapConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/texmapConfig.cmake ${PROJECT_BINARY_DIR}/texmapConfigVersion.cmake DESTINATION ${TEXMAP_CMAKE_DIR})

if(TEXMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
