// Helpers for tests: temporary folders, files, and running the texmap binary.
#pragma once

#include <string>

namespace texmap::test {

// A fresh folder under the system temp dir, removed on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

void write_text(const std::string& path, const std::string& text);
std::string read_text(const std::string& path);
bool file_exists(const std::string& path);

struct RunResult {
  int exit_code = -1;
  std::string out, err;
};
// Runs `binary args` through /bin/sh (args are passed as written: quote them yourself).
RunResult run(const std::string& binary, const std::string& args);

// Runs `binary args` (split on spaces, no shell) and measures it: wall time and peak memory (ru_maxrss of the process
// and every child it waited for).
struct MeasuredRun : RunResult {
  double seconds = 0;
  long peak_kb = 0;
};
MeasuredRun run_measured(const std::string& binary, const std::string& args);

}  // namespace texmap::test
