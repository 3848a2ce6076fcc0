# texmap-core: the command line itself; texmap: its launcher (launcher.cpp), the program users run.
add_executable(texmap_core
  main.cpp
  cli_common.cpp
  cmd_batch.cpp
  cmd_bump.cpp
  cmd_convert.cpp
  cmd_hypertexture.cpp
  cmd_displace.cpp
  cmd_envmap.cpp
  cmd_bake.cpp
  cmd_info.cpp
  cmd_lookup.cpp
  cmd_patch.cpp
  patch_options.cpp
  cmd_preview.cpp
  preview_options.cpp
  texture_options.cpp
  cmd_project.cpp
  scene_job.cpp
  cmd_solid.cpp
  projection_cli.cpp
  parse_values.cpp
  report_json.cpp
  write_options.cpp
  io_paths.cpp
)
set_target_properties(texmap_core PROPERTIES OUTPUT_NAME texmap-core)
target_link_libraries(texmap_core PRIVATE texmap_hypertexture texmap_patch texmap_mapping texmap_mesh CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
# The command line's own files are option parsing and report writing, none of it hot; most of their build time is
# -O3 code generation of CLI11's header-only parser in every file (measured: a precompiled header of CLI11 and nlohmann/json saved 7 s of 105; -O1 saves 37 s): -O1 here.
target_compile_options(texmap_core PRIVATE $<$<CONFIG:Release>:-O1>)
texmap_own_code(texmap_core)

# Where the install puts texmap-core, relative to texmap (bin -> libexec/texmap).
file(RELATIVE_PATH TEXMAP_CORE_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBEXECDIR}/texmap/texmap-core)
add_executable(texmap launcher.cpp)
target_compile_definitions(texmap PRIVATE TEXMAP_CORE_FROM_BIN="${TEXMAP_CORE_FROM_BIN}")
# No C++ library: nothing in it uses one, and --as-needed drops what the C++ driver links by default.
target_compile_options(texmap PRIVATE -fno-exceptions -fno-rtti)
target_link_options(texmap PRIVATE -Wl,--as-needed)
add_dependencies(texmap texmap_core)  # (building texmap builds what it starts)
texmap_own_code(texmap)
