// One fuzz target per reader. Built two ways from the same source:
//  - with -DTEXMAP_FUZZ=ON (clang, -fsanitize=fuzzer,address,undefined): each target is a libFuzzer executable;
//  - in every normal build: all targets in one replay executable (replay_main.cpp) that runs the seed corpus and every
//    input that ever crashed a reader (tests/fuzz/regressions/TARGET/) through them as a ctest test.
// A target returns normally for any input: a clear MeshError (or UsageError) is the expected answer to a bad file;
// a crash, a sanitizer report, a hang or an allocation out of proportion is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace texmap::fuzz {

using TargetFn = int (*)(const uint8_t*, size_t);
struct Registrar {
  Registrar(const char* name, TargetFn fn);
};

// Writes the input to a per-process scratch file with the given extension (readers take paths, and choose the
// format by extension) and returns its path.
std::string scratch_file(const uint8_t* data, size_t size, const std::string& ext);
// A second scratch path (for writing and reading back), same folder.
std::string scratch_path(const std::string& tag, const std::string& ext);

// Aborts with a message: a finding (libFuzzer saves the input).
[[noreturn]] void finding(const std::string& what);

}  // namespace texmap::fuzz

#ifdef TEXMAP_LIBFUZZER
#define TEXMAP_FUZZ_TARGET(name) extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
#else
#define TEXMAP_FUZZ_TARGET(name)                                                   \
  static int fuzz_target_##name(const uint8_t* data, size_t size);                \
  static const texmap::fuzz::Registrar registrar_##name(#name, fuzz_target_##name); \
  static int fuzz_target_##name(const uint8_t* data, size_t size)
#endif
