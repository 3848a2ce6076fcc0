// Every path a command reads and writes, checked together before any work starts (in the first milliseconds rather
// than after a long job): an output that is an input (unless --in-place allows that one pair) or another output is a
// usage error (UsageError, exit 2) naming both options; a folder that does not exist, a path that is a folder, or a
// format that cannot hold what the command will write is a MeshError naming the file (exit 1, as a failed write).
#pragma once

#include "mesh/formats.h"

#include <string>
#include <vector>

namespace texmap::cli {

// What a command adds to the mesh it writes, so a format that cannot hold it is refused up front.
enum MeshAdds : unsigned { kAddsNothing = 0, kAddsUVs = 1, kAddsNormals = 2, kAddsColors = 4 };

class IoPlan {
 public:
  // Paths that are empty are skipped (an option not given); "-" (stdout) is never a file. A .gltf/.glb input brings
  // the files it refers to (buffers, images) as inputs too, and a .gltf output its .bin as an output.
  IoPlan& read(const std::string& option, const std::string& path);
  IoPlan& reads(const std::string& option, const std::vector<std::string>& paths);
  // The mesh output; `in_place` lets it be the (first) mesh input.
  IoPlan& write_mesh(const std::string& option, const std::string& path, unsigned adds, const WriteOptions& w,
                     bool in_place = false);
  IoPlan& write_image(const std::string& option, const std::string& path);
  IoPlan& write_json(const std::string& option, const std::string& path);
  // Throws for the first problem found.
  void check() const;

 private:
  struct Entry {
    std::string option, path;
    enum Kind { Mesh, Image, Json, Sidecar } kind = Mesh;  // Sidecar: a .gltf output's .bin
    unsigned adds = 0;
    bool in_place = false, drop_attributes = false;
    bool first = false;  // an input: the first one, or a file it refers to (a .gltf's buffers and images)
  };
  std::vector<Entry> inputs_, outputs_;
};

}  // namespace texmap::cli
