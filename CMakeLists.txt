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
find_package(embree 3 CONFIG REQUIRED)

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
# The project's warnings, on an interface target each of its own targets links (texmap_own_code), not on the
# directory: a consumer of the installed libraries gets none of them (BUILD_INTERFACE: the export does not name it).
# No -Wno-error exceptions: OpenMesh's one false positive is silenced where its property vectors are instantiated
# (mesh/openmesh_properties.cpp), nowhere else.
add_library(texmap_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # -Wshadow: a shadowed per-thread accumulator once hid the real one (project_mesh.cpp's assign()).
  target_compile_options(texmap_warnings INTERFACE -Wall -Wextra -Wshadow -Wno-unused-parameter $<$<BOOL:${TEXMAP_WERROR}>:-Werror>)
endif()
function(texmap_own_code)
  foreach(t ${ARGN})
    target_link_libraries(${t} PRIVATE $<BUILD_INTERFACE:texmap_warnings>)
  endforeach()
endfunction()
# Configure-time check that no target of the tree was left without them (a new test or tool, say).
function(texmap_check_own_code dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(type MATCHES "LIBRARY|EXECUTABLE" AND NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(libs ${t} LINK_LIBRARIES)
      if(NOT "$<BUILD_INTERFACE:texmap_warnings>" IN_LIST libs)
        message(FATAL_ERROR "target ${t} (${dir}) does not take the project's warnings: add it to texmap_own_code")
      endif()
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(d ${subdirs})
    texmap_check_own_code(${d})
  endforeach()
endfunction()

if(TEXMAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TEXMAP_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(mesh)
  add_subdirectory(tests/fuzz)
  texmap_check_own_code(${PROJECT_SOURCE_DIR})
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
install(TARGETS texmap_core RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/texmap)
install(DIRECTORY mesh mapping DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/texmap FILES_MATCHING PATTERN "*.h")
install(EXPORT texmapTargets NAMESPACE texmap:: DESTINATION ${TEXMAP_CMAKE_DIR})
# The config's template, written here (a bracket argument: no substitution but configure_package_config_file's @...@)
# so that the top level keeps to the design's folders.
file(WRITE ${PROJECT_BINARY_DIR}/texmapConfig.cmake.in [=[
# texmap's package config: find_package(texmap CONFIG) gives texmap::mesh, texmap::mapping, texmap::patch and
# texmap::hypertexture (static libraries), and finds texmap's own dependencies again, the same way its build does.
@PACKAGE_INIT@
set(_texmap_prefix "${PACKAGE_PREFIX_DIR}")  # before the dependencies' own configs overwrite PACKAGE_PREFIX_DIR

include(CMakeFindDependencyMacro)
# OpenMesh first and in CONFIG mode: CGAL ships a FindOpenMesh.cmake that fails against Debian's config.
find_dependency(OpenMesh CONFIG)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_dependency(CGAL)
find_dependency(draco)
find_dependency(nlohmann_json 3.10 CONFIG)  # texmap::mesh's glTF layer (header-only; named by the static library)
find_dependency(TBB)
find_dependency(Eigen3 NO_MODULE)
find_dependency(embree 3 CONFIG)
# OpenSubdiv 3.5's CMake config names libosdCPU.a, which Debian does not ship: the same wrapper as texmap's build.
if(NOT TARGET OpenSubdiv::osdCPU)
  find_path(TEXMAP_OPENSUBDIV_INCLUDE_DIR opensubdiv/far/topologyRefiner.h)
  find_library(TEXMAP_OPENSUBDIV_CPU_LIBRARY osdCPU)
  if(NOT TEXMAP_OPENSUBDIV_INCLUDE_DIR OR NOT TEXMAP_OPENSUBDIV_CPU_LIBRARY)
    set(texmap_FOUND FALSE)
    set(texmap_NOT_FOUND_MESSAGE "texmap needs OpenSubdiv (Debian: libosd-dev)")
    return()
  endif()
  add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
  set_target_properties(OpenSubdiv::osdCPU PROPERTIES IMPORTED_LOCATION "${TEXMAP_OPENSUBDIV_CPU_LIBRARY}"
                                                      INTERFACE_INCLUDE_DIRECTORIES "${TEXMAP_OPENSUBDIV_INCLUDE_DIR}")
endif()

include("${CMAKE_CURRENT_LIST_DIR}/texmapTargets.cmake")
# The image module beside the installed libraries, wherever this prefix now is: code that includes
# mapping/texture/image.h registers it (see set_image_module_path).
set_property(TARGET texmap::mapping APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS
             TEXMAP_IMAGEIO_MODULE_PATH="${_texmap_prefix}/@CMAKE_INSTALL_LIBDIR@/texmap/libtexmap_imageio.so")
check_required_components(texmap)
]=])
configure_package_config_file(${PROJECT_BINARY_DIR}/texmapConfig.cmake.in ${PROJECT_BINARY_DIR}/texmapConfig.cmake INSTALL_DESTINATION ${TEXMAP_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/texmapConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/texmapConfig.cmake ${PROJECT_BINARY_DIR}/texmapConfigVersion.cmake DESTINATION ${TEXMAP_CMAKE_DIR})

if(TEXMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
texmap_check_own_code(${PROJECT_SOURCE_DIR})
