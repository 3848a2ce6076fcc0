// The body shared by the mesh reader targets: read the input as a file of one format; errors are answers.
#pragma once

#include "fuzz_target.h"
#include "mesh/mesh_io.h"

namespace texmap::fuzz {

inline int read_as(const uint8_t* data, size_t size, const char* ext) {
  const std::string path = scratch_file(data, size, ext);
  try {
    Warnings w;
    Mesh m = read_mesh(path, w);
    (void)m;
  } catch (const MeshError&) {
  } catch (const UsageError&) {
  }
  return 0;
}

}  // namespace texmap::fuzz
