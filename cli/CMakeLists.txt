add_executable(texmap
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
target_link_libraries(texmap PRIVATE texmap_hypertexture texmap_patch texmap_mapping texmap_mesh CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
# The command line's own files are option parsing and report writing, none of it hot; most of their build time is
# -O3 code generation of CLI11's header-only parser in every file (measured: a precompiled header of CLI11 and nlohmann/json saved 7 s of 105; -O1 saves 37 s): -O1 here.
target_compile_options(texmap PRIVATE $<$<CONFIG:Release>:-O1>)
texmap_own_code(texmap)
