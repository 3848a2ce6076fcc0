add_executable(texmap
  main.cpp
  cli_common.cpp
  cmd_bump.cpp
  cmd_convert.cpp
  cmd_envmap.cpp
  cmd_info.cpp
  cmd_lookup.cpp
  cmd_preview.cpp
  preview_options.cpp
  texture_options.cpp
  cmd_project.cpp
  projection_cli.cpp
  parse_values.cpp
  report_json.cpp
  write_options.cpp
)
target_link_libraries(texmap PRIVATE texmap_mapping texmap_mesh CLI11::CLI11 nlohmann_json::nlohmann_json)
