// Shared pieces of the texmap command line: message printing, exit codes, JSON output.
#pragma once

#include "mesh/diagnostics.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_soup.h"
#include "mapping/texture/image.h"

#include <nlohmann/json_fwd.hpp>

#include <functional>
#include <initializer_list>
#include <utility>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace texmap::cli {

enum ExitCode { kOk = 0, kBadInput = 1, kUsage = 2 };

struct Globals {
  bool quiet = false;  // no warnings or progress on stderr
  int threads = 0;     // --threads: worker threads (0: all cores)
  std::string progress = "auto";  // --progress: auto (a bar on a terminal), bar, json, none
  std::string direct_write = "auto";  // --direct-write: auto, on, off (texmap::set_direct_write)
  std::string free_replaced = "background";  // --free-replaced: background, now (texmap::set_free_replaced)
  // The job's report: its path once the command's paths passed their checks, the warnings said so far, the command.
  std::string report_path, command;
  std::vector<std::string> warnings;
  bool report_written = false;
  // texmap batch: jobs run inside it; plan_only asks a job only for its paths (IoPlan::check records them in
  // `planned` and throws PlanOnly instead of returning).
  bool in_batch = false, plan_only = false;
  struct PlannedPath {
    std::string option, path;
    bool output;
  };
  std::vector<PlannedPath> planned;
  std::string last_error;  // the message of the last failure
};
struct PlanOnly {};

// The whole command line of one job (argv[0] is the program's name): parse, run, exit code. texmap batch runs its
// jobs through it, each with a fresh set of options.
int run_texmap(int argc, const char* const* argv);

// Writes the command's report (--report): j with "schema": 1, the command, "exit_code" 0 and the warnings.
void write_report(nlohmann::json j, const std::string& path);
// After a failure: a report with the exit code, the message and the warnings, when the command has a --report
// whose path passed its checks and no report was written yet (never over an input: the checks came first).
void write_failure_report(int exit_code, const std::string& message);
Globals& globals();

// The library names settings by field ({{Struct::field}} markers, see field() in mesh/diagnostics.h); each command
// names the flag it exposes for each field, and every message printed or reported says the flag.
void name_fields(const CLI::App& sub, std::initializer_list<std::pair<const char*, std::string>> fields);
std::string translate_fields(const std::string& message);  // for the running command (globals().command)

void print_warnings(const Warnings& w);
void print_error(const std::string& message);
void print_info(const std::string& message);  // stderr, unless --quiet

// One stage of a job (reading, projection, refinement, tessellation, baking, writing) as --progress shows it:
// with --progress json, one JSON object per line on stderr, {"stage", "done", "total", "seconds"} (seconds since the
// stage began; "total" null when unknown, negative), when the stage begins, at most 4 times a second while it runs, and when it
// ends; with a bar (a terminal, or --progress bar), one line rewritten in place for stages that report rounds.
class Stage {
 public:
  explicit Stage(std::string name, double total = 1);
  ~Stage();
  void update(double done);                                // rate-limited
  void update(double done, const nlohmann::json& extra);  // (extra fields in the JSON line)
  void finish();                                                    // done = total (once; the destructor calls it)

 private:
  void emit(double done, const nlohmann::json& extra, bool force);
  std::string name_;
  double total_;
  double start_, last_ = -1, last_done_ = 0;
  bool finished_ = false, shown_ = false;
};

// A stage whose work comes in refinement rounds: the callback the mapping library calls after each round.
struct Progress {
  explicit Progress(std::string what, int max_rounds = 0);
  std::function<void(int, size_t)> callback();
  void finish() { stage_.finish(); }

 private:
  Stage stage_;
};

// Reading and writing meshes as stages.
Mesh read_mesh_staged(const std::string& path, Warnings& w, const BuildOptions& options = {});
WriteReport write_mesh_staged(const Mesh& mesh, const std::string& path, const WriteOptions& opt);
Image read_image_staged(const std::string& path);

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
Runner add_bake_command(CLI::App& app);
Runner add_displace_command(CLI::App& app);
Runner add_solid_command(CLI::App& app);
Runner add_hypertexture_command(CLI::App& app);
Runner add_patch_command(CLI::App& app);
Runner add_batch_command(CLI::App& app);

}  // namespace texmap::cli
