// texmap: mesh texturing and UV parameterization from the command line.
#include "cli_common.h"
#include "malloc_tunables.h"

#include "mapping/texture/image.h"
#include "mesh/atomic_file.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>
#include <optional>

namespace texmap::cli {

int run_texmap(int argc, const char* const* argv) {
  using namespace texmap;
  CLI::App app{"texmap: mesh texturing and UV parameterization.\n"
               "Meshes: .obj .ply .off .stl .drc .gltf .glb (chosen by extension).\n"
               "Exit codes: 0 success, 1 bad input or a failure while working, 2 wrong usage.\n"
               "Messages go to stderr; stdout carries only what you ask for (e.g. --json -).",
               "texmap"};
  app.set_version_flag("--version", "texmap 0.1.0");
  app.add_flag("-q,--quiet", globals().quiet, "No warnings or progress on stderr (errors are still printed)");
  app.add_option("--threads", globals().threads,
                 "Worker threads (oneTBB's and OpenImageIO's pools), e.g. a farm slot's cores; 0 = every core. Outputs "
                 "are bit-identical for every count")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  app.add_option("--progress", globals().progress,
                 "auto: a progress line on a terminal; bar: always; json: one JSON object per line on stderr "
                 "({\"stage\", \"done\", \"total\", \"seconds\"}) for each stage's start, end, and up to 4 times a "
                 "second between (farm logs); none")
      ->check(CLI::IsMember({"auto", "bar", "json", "none"}))
      ->capture_default_str();
  app.add_option("--direct-write", globals().direct_write,
                 "Files over 4 MB written past the page cache (O_DIRECT). auto: on local disks (ext4, XFS, btrfs), where "
                 "it saves the copy into the cache and the fresh memory the cache would take (a 190 MB OBJ's write right "
                 "after another large job: 0.243 -> 0.209 s); but a program reading the file next reads it from the disk. "
                 "on: on any filesystem that takes it; off: never")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  app.add_option("--free-replaced", globals().free_replaced,
                 "An output of 16 MB or more written over an existing file: background: the old file's disk space is "
                 "freed by `rm` in a process of its own once the new file is in place, and texmap does not wait for it "
                 "(on a disk mounted with discard, freeing a 190 MB OBJ took 43 ms); now: texmap frees it before it "
                 "returns. Either way the old file stays whole at its path until the new one replaces it")
      ->check(CLI::IsMember({"background", "now"}))
      ->capture_default_str();
  // A studio preset: TOML (CLI11's reader), the command's options under [command] (e.g. [project] onto = "sphere");
  // the command line wins over the file.
  app.set_config("--config", "", "Read options from this TOML file first (the command line wins)")->check(CLI::ExistingFile);
  bool print_config = false;
  app.add_flag("--print-config", print_config, "Print the effective options (file, command line, defaults) as TOML to stdout, and do nothing else");
  app.require_subcommand(1);
  app.fallthrough();
  std::map<CLI::App*, Runner> runners;
  auto reg = [&](Runner (*add)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    Runner r = add(app);
    runners[app.get_subcommands({})[before]] = r;
  };
  reg(add_info_command);
  reg(add_convert_command);
  reg(add_project_command);
  reg(add_lookup_command);
  reg(add_preview_command);
  reg(add_bump_command);
  reg(add_displace_command);
  reg(add_solid_command);
  reg(add_hypertexture_command);
  reg(add_patch_command);
  reg(add_envmap_command);
  reg(add_bake_command);
  reg(add_batch_command);
  // The top-level list shows each command's first line; the rest of its description is the footer of its own --help.
  for (CLI::App* sub : app.get_subcommands({})) {
    const std::string d = sub->get_description();
    const size_t nl = d.find('\n');
    if (nl == std::string::npos) continue;
    sub->description(d.substr(0, nl));
    sub->footer("\n" + d.substr(nl + 1));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(e.what());
    globals().last_error = e.what();
    std::fprintf(stderr, "Run 'texmap --help' or 'texmap <command> --help' for usage.\n");
    return kUsage;
  }
  if (print_config) {  // the job's own options only: the globals, then the command's section
    std::string text = "quiet=" + std::string(globals().quiet ? "true" : "false") + "\nthreads=" + std::to_string(globals().threads) +
                       "\nprogress=\"" + globals().progress + "\"\ndirect-write=\"" + globals().direct_write +
                       "\"\nfree-replaced=\"" + globals().free_replaced + "\"\n";
    // Options left unset (no default, e.g. max-uv-error) print as key="", which CLI11 cannot read back into a number
    // or a list: they are left out, so the printed file runs as it is.
    auto set_only = [](const std::string& section) {
      std::string kept;
      size_t at = 0;
      while (at < section.size()) {
        const size_t nl = std::min(section.find('\n', at), section.size());
        const std::string line = section.substr(at, nl - at);
        if (!(line.size() >= 3 && line.compare(line.size() - 3, 3, "=\"\"") == 0)) kept += line + "\n";
        at = nl + 1;
      }
      return kept;
    };
    for (CLI::App* sub : app.get_subcommands()) text += "\n[" + sub->get_name() + "]\n" + set_only(sub->config_to_str(true, false));
    std::fputs(text.c_str(), stdout);
    return kOk;
  }
  // The cap holds for the whole job: every parallel loop runs inside it (a batch's jobs each in their own arena).
  std::optional<tbb::global_control> threads;
  if (globals().threads > 0 && !globals().in_batch)
    threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(globals().threads));
  if (!globals().in_batch) texmap::set_image_threads(globals().threads);
  if (!globals().in_batch)
    texmap::set_direct_write(globals().direct_write == "on"    ? texmap::DirectWrite::On
                             : globals().direct_write == "off" ? texmap::DirectWrite::Off
                                                               : texmap::DirectWrite::Auto);
  if (!globals().in_batch)
    texmap::set_free_replaced(globals().free_replaced == "now" ? texmap::FreeReplaced::Now : texmap::FreeReplaced::Background);
  std::optional<tbb::task_arena> arena;
  if (globals().threads > 0) arena.emplace(globals().threads);
  auto fail = [](int code, const std::string& message) {
    print_error(message);
    globals().last_error = translate_fields(message);
    write_failure_report(code, message);
    return code;
  };
  auto run = [&]() -> int {
    try {
      for (CLI::App* sub : app.get_subcommands())
        if (runners.count(sub)) {
          globals().command = sub->get_name();
          return runners[sub]();
        }
      print_error("no command given");
      return kUsage;
    } catch (const PlanOnly&) {  // texmap batch asked only for the job's paths: they are in globals().planned
      return kOk;
    } catch (const texmap::UsageError& e) {
      return fail(kUsage, e.what());
    } catch (const texmap::MeshError& e) {
      return fail(kBadInput, e.what());
    } catch (const std::bad_alloc&) {
      return fail(kBadInput, "out of memory");
    } catch (const std::exception& e) {
      return fail(kBadInput, e.what());
    }
  };
  return arena ? arena->execute(run) : run();
}

}  // namespace texmap::cli

int main(int argc, char** argv) {
  texmap::reexec_with_malloc_tunables(argv);
  return texmap::cli::run_texmap(argc, argv);
}
