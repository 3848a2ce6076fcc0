// texmap batch --manifest FILE [--results FILE.jsonl] [--jobs K]: many jobs in one process (the process start and the
// image module's load paid once). Every job's paths are checked against every other job's before any job starts;
// a failing job never stops the others; one result line per job; exit 1 if any failed.
#include "cli_common.h"

#include "mesh/atomic_file.h"
#include "mesh/mesh_io.h"
#include "mapping/texture/image.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <thread>

namespace texmap::cli {
namespace {

struct Job {
  size_t line = 0;               // in the manifest
  std::vector<std::string> args;  // the command and its arguments
  std::string error;             // set when the job cannot run (manifest or plan)
  int exit_code = -1;
  double seconds = 0, peak_mb = 0;
  std::string report;
  std::vector<Globals::PlannedPath> paths;
};

// Splits an options cell of a CSV row on spaces, with double quotes around arguments that hold spaces.
std::vector<std::string> split_args(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false, any = false;
  for (char ch : s) {
    if (ch == '"') {
      quoted = !quoted, any = true;
    } else if (ch == ' ' && !quoted) {
      if (any || !cur.empty()) out.push_back(cur);
      cur.clear(), any = false;
    } else {
      cur += ch;
    }
  }
  if (any || !cur.empty()) out.push_back(cur);
  return out;
}

// CSV cells with double-quote quoting ("" inside quotes is a quote).
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') cells.back() += '"', ++i;
    else if (ch == '"') quoted = !quoted;
    else if (ch == ',' && !quoted) cells.emplace_back();
    else cells.back() += ch;
  }
  return cells;
}

std::vector<Job> read_manifest(const std::string& path, const std::string& command) {
  std::ifstream in(path);
  if (!in) throw MeshError(path, "cannot open the manifest");
  std::vector<Job> jobs;
  const bool csv = lower_extension(path) == ".csv";
  std::vector<std::string> header;
  std::string line;
  for (size_t n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    Job j;
    j.line = n;
    if (csv) {
      const auto cells = csv_cells(line);
      if (header.empty()) {  // the header names the columns: command (or --command), input, output, options
        header = cells;
        for (auto& h : header) h.erase(0, h.find_first_not_of(' ')), h.erase(h.find_last_not_of(' ') + 1);
        continue;
      }
      std::string cmd = command, input, output, options;
      for (size_t c = 0; c < header.size() && c < cells.size(); ++c) {
        if (header[c] == "command") cmd = cells[c];
        else if (header[c] == "input") input = cells[c];
        else if (header[c] == "output") output = cells[c];
        else if (header[c] == "options") options = cells[c];
      }
      if (cmd.empty()) j.error = "no command (a 'command' column, or --command)";
      j.args.push_back(cmd);
      if (!input.empty()) j.args.push_back(input);
      if (!output.empty()) j.args.push_back("-o"), j.args.push_back(output);
      for (auto& a : split_args(options)) j.args.push_back(a);
    } else {
      try {
        const auto v = nlohmann::json::parse(line);
        if (!v.is_object() || !v.contains("command") || !v["command"].is_string())
          throw std::runtime_error("expected {\"command\": \"...\", \"args\": [...]}");
        j.args.push_back(v["command"]);
        if (v.contains("args")) {
          if (!v["args"].is_array()) throw std::runtime_error("\"args\" must be an array of strings");
          for (const auto& a : v["args"]) {
            if (!a.is_string() && !a.is_number()) throw std::runtime_error("\"args\" must be an array of strings");
            j.args.push_back(a.is_string() ? a.get<std::string>() : a.dump());
          }
        }
      } catch (const std::exception& e) {
        j.error = path + ":" + std::to_string(n) + ": " + e.what();
      }
    }
    if (j.error.empty() && !j.args.empty() && j.args[0] == "batch") j.error = "a batch cannot run batch";
    jobs.push_back(std::move(j));
  }
  return jobs;
}

// Runs one job's command line in this thread, with the batch's globals as its defaults.
int run_job(const Job& j, const Globals& base, int threads, bool plan_only, Globals& after) {
  Globals& g = globals();
  const Globals saved = g;
  g = Globals{};
  g.quiet = base.quiet, g.progress = base.progress, g.threads = threads;
  g.direct_write = base.direct_write;  // (process-wide: the batch's own, whatever a job gives)
  g.free_replaced = base.free_replaced;
  g.in_batch = true, g.plan_only = plan_only;
  std::vector<std::string> argv{"texmap"};
  argv.insert(argv.end(), j.args.begin(), j.args.end());
  std::vector<const char*> cargv;
  for (const auto& a : argv) cargv.push_back(a.c_str());
  const int code = run_texmap(static_cast<int>(cargv.size()), cargv.data());
  after = g;
  g = saved;
  return code;
}

double peak_mb() {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024.0;
}

}  // namespace

Runner add_batch_command(CLI::App& app) {
  struct Opts {
    std::string manifest, results = "-", command;
    int jobs = 1;
  };
  auto c = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "batch",
      "Run many jobs in one process: a manifest of command lines (JSON Lines or CSV).\n"
      "JSON Lines: one job per line, {\"command\": \"project\", \"args\": [\"in.obj\", \"-o\", \"out.obj\", \"--onto\", "
      "\"sphere\"]}, the arguments as on the command line. CSV (by the .csv extension): a header naming the columns "
      "command, input, output, options (options: space-separated, \"quoted\" where they hold spaces); without a "
      "command column, --command names it. The global options (--threads, --progress, --quiet) apply to every job "
      "unless the job gives its own (--direct-write and --free-replaced are the batch's for every job). Every job's paths are checked against every other job's before any starts (two "
      "jobs writing one file, or a job overwriting a file another reads, fail those jobs with exit 2); a failing job "
      "never stops the others. One result line per job (JSON: job, line, command, exit_code, message, report, "
      "seconds, peak_memory_mb: the process's peak so far); exit 1 if any job failed.");
  sub->add_option("--manifest", c->manifest, "The jobs: .jsonl (JSON Lines) or .csv")->required()->check(CLI::ExistingFile);
  sub->add_option("--results", c->results, "Where the result lines go (JSON Lines; - for stdout)")->capture_default_str();
  sub->add_option("--command", c->command, "CSV without a command column: the command of every row");
  sub->add_option("--jobs", c->jobs, "Jobs at a time (the threads are divided between them)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  return [c]() {
    if (c->results != "-") {
      if (same_file(c->results, c->manifest)) throw UsageError("--results '" + c->results + "' is the manifest: it would be overwritten");
    }
    std::vector<Job> jobs = read_manifest(c->manifest, c->command);
    const Globals base = globals();
    const int total_threads = base.threads > 0 ? base.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int per_job = std::max(1, total_threads / c->jobs);
    // Plan: each job's paths, before any work.
    for (Job& j : jobs) {
      if (!j.error.empty()) continue;
      Globals after;
      const int code = run_job(j, base, per_job, true, after);
      if (code != kOk) j.exit_code = code, j.error = after.last_error.empty() ? "refused" : after.last_error;
      j.paths = after.planned;
      for (const auto& p : j.paths)
        if (p.output && p.option == "--report") j.report = p.path;
    }
    // The batch's own files: no job may write the manifest or the results, and the results may not replace any
    // job's input (refused before anything runs).
    for (Job& j : jobs)
      for (const auto& p : j.paths) {
        if (p.path == "-") continue;
        if (c->results != "-" && same_file(p.path, c->results)) {
          if (!p.output) throw UsageError("--results '" + c->results + "' is an input of job " + std::to_string(&j - jobs.data() + 1) + ": it would be overwritten");
          if (j.error.empty()) j.error = p.option + " '" + p.path + "' is the batch's --results file", j.exit_code = kUsage;
        }
        if (p.output && same_file(p.path, c->manifest) && j.error.empty())
          j.error = p.option + " '" + p.path + "' is the batch's manifest; this job would overwrite it", j.exit_code = kUsage;
      }
    // Across jobs: an output that another job writes too, or that another job reads (a chain: only in order, --jobs 1).
    for (size_t a = 0; a < jobs.size(); ++a)
      for (size_t b = 0; b < jobs.size(); ++b) {
        if (a == b || !jobs[a].error.empty()) continue;
        for (const auto& out : jobs[a].paths) {
          if (!out.output || out.path == "-") continue;
          for (const auto& other : jobs[b].paths) {
            if (other.path == "-" || !same_file(out.path, other.path)) continue;
            std::string why;
            if (other.output && b < a) why = "job " + std::to_string(b + 1) + " writes it too";
            else if (!other.output && b < a) why = "job " + std::to_string(b + 1) + " reads it";
            else if (!other.output && b > a && c->jobs > 1) why = "job " + std::to_string(b + 1) + " reads it (a chain runs in order only with --jobs 1)";
            if (!why.empty() && jobs[a].error.empty()) {
              jobs[a].error = out.option + " '" + out.path + "': " + why + "; this job would overwrite it";
              jobs[a].exit_code = kUsage;
            }
          }
        }
      }
    // Results, in manifest order as each job ends (one writer).
    std::mutex mu;
    std::unique_ptr<AtomicFile> af;
    std::unique_ptr<OutFile> out;
    if (c->results != "-") {
      af = std::make_unique<AtomicFile>(c->results);
      out = std::make_unique<OutFile>(af->temp_path(), c->results);
    }
    std::vector<char> done(jobs.size(), 0);
    size_t next_out = 0;
    auto result_line = [&](size_t i) {
      const Job& j = jobs[i];
      nlohmann::ordered_json r = {{"job", i + 1},
                                  {"line", j.line},
                                  {"command", j.args.empty() ? "" : j.args[0]},
                                  {"exit_code", j.exit_code},
                                  {"message", j.error},
                                  {"report", j.report.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(j.report)},
                                  {"seconds", j.seconds},
                                  {"peak_memory_mb", j.peak_mb}};
      return r.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";  // messages may quote a file's bytes
    };
    auto finished = [&](size_t i) {
      std::lock_guard<std::mutex> lock(mu);
      done[i] = 1;
      for (; next_out < jobs.size() && done[next_out]; ++next_out) {
        const std::string l = result_line(next_out);
        if (out) out->write(l);
        else std::fwrite(l.data(), 1, l.size(), stdout), std::fflush(stdout);
      }
    };
    std::atomic<size_t> next{0};
    auto worker = [&]() {
      for (size_t i; (i = next++) < jobs.size();) {
        Job& j = jobs[i];
        if (j.error.empty()) {
          const auto t0 = std::chrono::steady_clock::now();
          Globals after;
          j.exit_code = run_job(j, base, per_job, false, after);
          j.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          if (j.exit_code != kOk) j.error = after.last_error;
          j.peak_mb = peak_mb();
        } else if (j.exit_code < 0) {
          j.exit_code = kUsage;
        }
        finished(i);
      }
    };
    std::vector<std::thread> pool;
    for (int k = 1; k < c->jobs; ++k) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (out) out->close(), af->commit();
    size_t failed = 0;
    for (const Job& j : jobs) failed += j.exit_code != kOk;
    print_info("batch: " + std::to_string(jobs.size() - failed) + " of " + std::to_string(jobs.size()) + " job(s) succeeded");
    return failed ? kBadInput : kOk;
  };
}

}  // namespace texmap::cli
