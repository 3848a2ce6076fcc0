#include "cli_common.h"

#include "mesh/atomic_file.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <iostream>
#include <unistd.h>

namespace texmap::cli {

Globals& globals() {
  static thread_local Globals g;  // per thread: texmap batch --jobs K runs jobs side by side
  return g;
}

namespace {
std::mutex fields_mu;
std::map<std::string, std::map<std::string, std::string>>& field_flags() {  // command -> field -> flag
  static std::map<std::string, std::map<std::string, std::string>> m;
  return m;
}
}  // namespace

void name_fields(const CLI::App& sub, std::initializer_list<std::pair<const char*, std::string>> fields) {
  std::lock_guard<std::mutex> lock(fields_mu);
  auto& m = field_flags()[sub.get_name()];
  for (const auto& [f, flag] : fields) m[f] = flag;
}

std::string translate_fields(const std::string& message) {
  if (message.find("{{") == std::string::npos) return message;
  std::lock_guard<std::mutex> lock(fields_mu);
  const auto cmd = field_flags().find(globals().command);
  std::string out;
  size_t i = 0;
  while (true) {
    const size_t b = message.find("{{", i);
    const size_t e = b == std::string::npos ? b : message.find("}}", b + 2);
    if (e == std::string::npos) break;
    const std::string f = message.substr(b + 2, e - b - 2);
    out += message.substr(i, b - i);
    std::string flag;
    if (cmd != field_flags().end() && cmd->second.count(f)) flag = cmd->second.at(f);
    out += flag.empty() ? f : flag;  // a field no flag of this command sets: named as the library names it
    i = e + 2;
  }
  return out + message.substr(i);
}

void print_warnings(const Warnings& w) {
  for (const auto& d : w.items) globals().warnings.push_back(translate_fields(d.str()));
  if (globals().quiet) return;
  for (const auto& d : w.items) std::fprintf(stderr, "texmap: warning: %s\n", translate_fields(d.str()).c_str());
}

void print_error(const std::string& message) { std::fprintf(stderr, "texmap: error: %s\n", translate_fields(message).c_str()); }

void print_info(const std::string& message) {
  const std::string m = translate_fields(message);
  if (m.rfind("warning: ", 0) == 0) globals().warnings.push_back(m.substr(9));
  if (!globals().quiet) std::fprintf(stderr, "texmap: %s\n", m.c_str());
}

void write_report(nlohmann::json j, const std::string& path) {
  j["schema"] = 1;
  j["command"] = globals().command;
  j["exit_code"] = 0;
  j["warnings"] = globals().warnings;
  write_json(j, path);
  if (path == globals().report_path) globals().report_written = true;
}

void write_failure_report(int exit_code, const std::string& message) {
  Globals& g = globals();
  if (g.report_path.empty() || g.report_written) return;
  const nlohmann::json j = {{"schema", 1}, {"command", g.command}, {"exit_code", exit_code}, {"error", translate_fields(message)}, {"warnings", g.warnings}};
  try {
    write_json(j, g.report_path);
    g.report_written = true;
  } catch (const std::exception&) {  // the failure's own message is already printed; this one would hide it
  }
}

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
bool json_progress() { return globals().progress == "json"; }
bool bar_progress() {
  return !globals().quiet && (globals().progress == "bar" || (globals().progress == "auto" && isatty(2)));
}
}  // namespace

Stage::Stage(std::string name, double total) : name_(std::move(name)), total_(total), start_(now()) {
  emit(0, nullptr, true);
}
Stage::~Stage() { finish(); }

void Stage::update(double done) { emit(done, nullptr, false); }
void Stage::update(double done, const nlohmann::json& extra) { emit(done, extra, false); }

void Stage::finish() {
  if (finished_) return;
  finished_ = true;
  if (last_done_ < total_ && total_ > 1) total_ = last_done_;  // rounds that stopped early: the work is all done
  emit(total_, nullptr, true);
  if (shown_) std::fprintf(stderr, "\n");
  shown_ = false;
}

void Stage::emit(double done, const nlohmann::json& extra, bool force) {
  const double t = now();
  last_done_ = std::max(last_done_, done);
  if (!force && last_ >= 0 && t - last_ < 0.25) return;
  last_ = t;
  if (json_progress()) {  // --progress json is asked for: shown even with --quiet
    nlohmann::ordered_json j = {{"stage", name_}, {"done", done}, {"total", total_ >= 0 ? nlohmann::ordered_json(total_) : nlohmann::ordered_json()},
                                {"seconds", std::round((t - start_) * 1e4) / 1e4}};
    if (extra.is_object())
      for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
    const std::string line = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    std::fwrite(line.data(), 1, line.size(), stderr);
    std::fflush(stderr);
  } else if (bar_progress() && extra.is_object() && extra.contains("faces")) {
    std::fprintf(stderr, "\rtexmap: %s: round %.0f, %s faces   ", name_.c_str(), done, extra["faces"].dump().c_str());
    std::fflush(stderr);
    shown_ = true;
  }
}

Progress::Progress(std::string what, int max_rounds) : stage_(std::move(what), max_rounds) {}
std::function<void(int, size_t)> Progress::callback() {
  return [this](int round, size_t faces) { stage_.update(round, {{"faces", faces}}); };
}

Mesh read_mesh_staged(const std::string& path, Warnings& w, const BuildOptions& options) {
  Stage s("read");
  return read_mesh(path, w, options);
}
Image read_image_staged(const std::string& path) {
  Stage s("read image");
  return read_image(path);
}
WriteReport write_mesh_staged(const Mesh& mesh, const std::string& path, const WriteOptions& opt) {
  Stage s("write");
  return write_mesh(mesh, path, opt);
}

void write_json(const nlohmann::json& j, const std::string& path) {
  // A path or a name that is not UTF-8 (a file named in Latin-1) cannot be a JSON string: its bad bytes become
  // U+FFFD instead of the report failing after the work is done.
  const std::string text = j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  if (path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
    return;
  }
  AtomicFile af(path);
  OutFile out(af);
  out.write(text);
  out.close();
  af.commit();
}

}  // namespace texmap::cli
