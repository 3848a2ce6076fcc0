// Replays files through the fuzz targets without libFuzzer: `texmap_fuzz_replay DIR...`, where each DIR holds one
// folder per target (obj/, ply/, drc/, ...). Every input must come back without a crash or a sanitizer report; the
// ctest test runs the seed corpus and every kept regression in every build.
#include "fuzz_target.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

namespace texmap::fuzz {
std::map<std::string, TargetFn>& registry();
}

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  auto& reg = texmap::fuzz::registry();
  size_t ran = 0;
  for (int a = 1; a < argc; ++a) {
    if (!fs::is_directory(argv[a])) {
      std::fprintf(stderr, "replay: %s is not a folder\n", argv[a]);
      return 2;
    }
    for (const auto& sub : fs::directory_iterator(argv[a])) {
      if (!sub.is_directory()) continue;
      const std::string target = sub.path().filename().string();
      auto it = reg.find(target);
      if (it == reg.end()) {
        std::fprintf(stderr, "replay: no fuzz target named '%s' (folder %s)\n", target.c_str(), sub.path().c_str());
        return 2;
      }
      std::vector<fs::path> files;
      for (const auto& f : fs::directory_iterator(sub.path()))
        if (f.is_regular_file()) files.push_back(f.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) {
        std::ifstream in(f, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        it->second(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
        ++ran;
      }
    }
  }
  std::printf("replay: %zu input(s) through %zu target(s), no crash\n", ran, reg.size());
  return ran > 0 ? 0 : 1;
}
