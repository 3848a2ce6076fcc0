// libFuzzer target: the glTF reader (GLB container or JSON text, buffers, accessors, node graph), every plain
// primitive built as a mesh, and the scene written back (the assembler's checks, compaction and remapping).
// Draco primitives are not decoded here: Draco's decoder is the drc target's, and its known slow paths (seconds for
// a few hundred bytes) are bounded in the product by the child process's time limit, which the sanitized in-process
// decode does not have. Written with Draco when the file has any, they are kept, not decoded.
#include "fuzz_target.h"
#include "mesh/gltf_scene.h"

TEXMAP_FUZZ_TARGET(gltf) {
  const bool glb = size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F';
  const std::string path = texmap::fuzz::scratch_file(data, size, glb ? ".glb" : ".gltf");
  try {
    texmap::Warnings w;
    texmap::GltfScene s = texmap::GltfScene::read(path, w);
    bool any_draco = false;
    for (size_t i = 0; i < s.primitives().size() && i < 8; ++i) {
      if (s.primitives()[i].draco) {
        any_draco = true;
        continue;
      }
      try {
        s.set_mesh(i, s.mesh(i, w));
      } catch (const texmap::MeshError&) {
      }
    }
    texmap::WriteOptions o;
    o.gltf_draco = any_draco;
    s.write(texmap::fuzz::scratch_path("out", ".glb"), o);
  } catch (const texmap::MeshError&) {
  } catch (const texmap::UsageError&) {
  }
  return 0;
}
