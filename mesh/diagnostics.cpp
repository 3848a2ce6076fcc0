#include "diagnostics.h"

namespace texmap {

std::string Diagnostic::str() const {
  std::string s;
  if (!file.empty()) {
    s += file;
    if (line > 0) s += ":" + std::to_string(line);
    s += ": ";
  }
  s += message;
  return s;
}

}  // namespace texmap
