// libFuzzer target: the OBJ reader and build_mesh; and the parallel OBJ parser against the serial one (differential:
// wherever the parallel one reads a text at all, at a chunk size of 7 bytes so chunk ends fall everywhere, the serial
// reader must accept it too and give the same soup, bit for bit).
#include "fuzz_mesh_readers.h"
#include "mesh/formats.h"
#include "mesh/obj_parallel_read.h"

#include <cstdlib>
#include <cstring>

namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace

TEXMAP_FUZZ_TARGET(obj) {
  texmap::fuzz::read_as(data, size, ".obj");
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  texmap::MeshSoup par;
  if (text.find('\0') != std::string_view::npos || !texmap::parse_obj_geometry_parallel(text, 7, par)) return 0;
  texmap::MeshSoup ser;
  try {
    texmap::Warnings w;
    ser = texmap::read_obj_soup(texmap::fuzz::scratch_file(data, size, ".obj"), w);
  } catch (const texmap::MeshError&) {
    std::abort();  // the parallel parser accepted what the serial reader refuses
  }
  if (!same_bits(ser.positions, par.positions) || !same_bits(ser.uv_pool, par.uv_pool) ||
      !same_bits(ser.normal_pool, par.normal_pool) || ser.face_offsets != par.face_offsets ||
      ser.corner_vertex != par.corner_vertex || ser.corner_uv != par.corner_uv || ser.corner_normal != par.corner_normal)
    std::abort();
  return 0;
}
