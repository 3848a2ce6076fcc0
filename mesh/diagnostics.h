// Errors and warnings that name the file and the element. The library never prints: it returns these.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace texmap {

struct Diagnostic {
  enum class Level { Warning, Error };
  Level level = Level::Error;
  std::string file;     // path as the user gave it ("" if none)
  long line = -1;       // 1-based line for text formats, -1 if not applicable
  std::string message;  // includes the element, e.g. "face 12: repeated vertex 7"

  // "file:line: message", "file: message" or "message".
  std::string str() const;
};

// At most `max` characters of untrusted text for a message (a hostile file's line can be megabytes long).
inline std::string excerpt(const std::string& text, size_t max = 60) {
  if (text.size() <= max) return text;
  return text.substr(0, max) + "... (" + std::to_string(text.size()) + " characters)";
}

// Thrown by readers and writers for a problem that stops the work (bad input, I/O failure).
class MeshError : public std::runtime_error {
 public:
  explicit MeshError(Diagnostic d) : std::runtime_error(d.str()), diag_(std::move(d)) {}
  MeshError(const std::string& file, long line, const std::string& message)
      : MeshError(Diagnostic{Diagnostic::Level::Error, file, line, message}) {}
  MeshError(const std::string& file, const std::string& message) : MeshError(file, -1, message) {}
  const Diagnostic& diagnostic() const { return diag_; }

 private:
  Diagnostic diag_;
};

// A library message names a caller's setting by its field, never by a command-line flag: field("WriteOptions::
// draco_speed") is the marker "{{WriteOptions::draco_speed}}", which the texmap command line replaces with its own
// flag for that field (each command maps the fields it exposes; cli::translate_fields), and a library caller reads as
// the field it set.
inline std::string field(const char* name) { return std::string("{{") + name + "}}"; }

// Thrown for wrong use of an option (exit code 2 in the CLI).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Warnings collected while working; the CLI prints them.
struct Warnings {
  std::vector<Diagnostic> items;
  void add(const std::string& file, long line, const std::string& message) {
    items.push_back({Diagnostic::Level::Warning, file, line, message});
  }
  void add(const std::string& file, const std::string& message) { add(file, -1, message); }
};

}  // namespace texmap
