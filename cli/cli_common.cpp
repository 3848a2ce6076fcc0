#include "cli_common.h"

#include "mesh/atomic_file.h"

#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace texmap::cli {

Globals& globals() {
  static Globals g;
  return g;
}

void print_warnings(const Warnings& w) {
  if (globals().quiet) return;
  for (const auto& d : w.items) std::fprintf(stderr, "texmap: warning: %s\n", d.str().c_str());
}

void print_error(const std::string& message) { std::fprintf(stderr, "texmap: error: %s\n", message.c_str()); }

void print_info(const std::string& message) {
  if (!globals().quiet) std::fprintf(stderr, "texmap: %s\n", message.c_str());
}

Progress::Progress(std::string what) : what_(std::move(what)), active_(!globals().quiet && isatty(2)) {}
Progress::~Progress() { finish(); }
std::function<void(int, size_t)> Progress::callback() {
  if (!active_) return {};
  return [this](int round, size_t faces) {
    std::fprintf(stderr, "\rtexmap: %s: round %d, %zu faces   ", what_.c_str(), round, faces);
    std::fflush(stderr);
    shown_ = true;
  };
}
void Progress::finish() {
  if (shown_) std::fprintf(stderr, "\n");
  shown_ = false;
}

void write_json(const nlohmann::json& j, const std::string& path) {
  const std::string text = j.dump(2) + "\n";
  if (path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
    return;
  }
  AtomicFile af(path);
  OutFile out(af.temp_path(), path);
  out.write(text);
  out.close();
  af.commit();
}

}  // namespace texmap::cli
