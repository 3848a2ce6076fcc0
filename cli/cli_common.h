// Shared pieces of the texmap command line: message printing, exit codes, JSON output.
#pragma once

#include "mesh/diagnostics.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace texmap::cli {

enum ExitCode { kOk = 0, kBadInput = 1, kUsage = 2 };

struct Globals {
  bool quiet = false;  // no warnings or progress on stderr
  int threads = 0;     // --threads: worker threads (0: all cores)
};
Globals& globals();

void print_warnings(const Warnings& w);
void print_error(const std::string& message);
void print_info(const std::string& message);  // stderr, unless --quiet

// A progress line on stderr for refinement rounds, shown only on a terminal and without --quiet; finish() ends it.
struct Progress {
  explicit Progress(std::string what);
  ~Progress();
  std::function<void(int, size_t)> callback();
  void finish();

 private:
  std::string what_;
  bool shown_ = false, active_ = false;
};

// Writes JSON to a file atomically ("-" for stdout).
void write_json(const nlohmann::json& j, const std::string& path);

// Each subcommand registers itself on the app and returns the function that runs it.
using Runner = std::function<int()>;
Runner add_info_command(CLI::App& app);
Runner add_convert_command(CLI::App& app);
Runner add_project_command(CLI::App& app);
Runner add_lookup_command(CLI::App& app);
Runner add_preview_command(CLI::App& app);
Runner add_bump_command(CLI::App& app);
Runner add_envmap_command(CLI::App& app);
Runner add_displace_command(CLI::App& app);
Runner add_solid_command(CLI::App& app);
Runner add_hypertexture_command(CLI::App& app);
Runner add_patch_command(CLI::App& app);

}  // namespace texmap::cli
