// libFuzzer target: the glTF reader (GLB container or JSON text, buffers, accessors, node graph, KHR_draco), every
// primitive built as a mesh, and the scene written back (the assembler's compaction and remapping).
#include "fuzz_target.h"
#include "mesh/gltf_scene.h"

TEXMAP_FUZZ_TARGET(gltf) {
  const bool glb = size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F';
  const std::string path = texmap::fuzz::scratch_file(data, size, glb ? ".glb" : ".gltf");
  try {
    texmap::Warnings w;
    texmap::GltfScene s = texmap::GltfScene::read(path, w);
    for (size_t i = 0; i < s.primitives().size() && i < 8; ++i) {
      try {
        s.set_mesh(i, s.mesh(i, w));
      } catch (const texmap::MeshError&) {
      }
    }
    (void)s.world_soup(w);
    s.write(texmap::fuzz::scratch_path("out", ".glb"), texmap::WriteOptions{});
  } catch (const texmap::MeshError&) {
  } catch (const texmap::UsageError&) {
  }
  return 0;
}
